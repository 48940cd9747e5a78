# Monte Carlo at 10,000 rpm: unbalance and bearing stiffness scatter, 32 samples.
# Run: .venv/bin/python -m fmu_scripts.sweep fmu_scripts/studies/monte_carlo.yaml
name: monte_carlo
design: random            # random: `samples` draws of every parameter (seeded)
samples: 32
seed: 2024
horizon: 0.2
output_interval: 1.0e-4
settle: 0.1
fixed:
  input_speed: 10000.0
  input_torque: 126.0
parameters:
  unbalance1.mass: {uniform: [0.1, 0.3]}            # kg
  unbalance1.eccentricity: {normal: [0.02, 0.002]}  # m: mean, standard deviation
  bearing.kyy: {loguniform: [1.0e8, 4.0e8]}         # N/m
  bearing.kzz: {loguniform: [2.0e8, 8.0e8]}         # N/m
