# Speed sweep of the paper case: 48 speeds, 1,000-12,000 rpm, constant 126 N.m; peaks of the
# start transient (0.15-0.3 s), not a steady-state critical-speed map.
# Run: .venv/bin/python -m fmu_scripts.sweep fmu_scripts/studies/speed_sweep.yaml
name: speed_sweep
design: grid              # grid: Cartesian product of the parameters' value lists
horizon: 0.3              # simulated time per case [s]
output_interval: 1.0e-4   # communication step [s]
settle: 0.15              # summaries over t >= settle: still the start transient, NOT steady
                          # (slowest modes decay with ~1.25 s; steady state: bin harmonic_response)
fixed:                    # start values of every case
  input_torque: 126.0
parameters:
  input_speed: {linspace: [1000, 12000, 48]}   # rpm
spectral:
  signals: [gear1.y, gear1.z]
  lines: {1X: 1, 2X: 2, mesh: mesh}   # multiples of speed/60, or "mesh" (mesh.frequency)
