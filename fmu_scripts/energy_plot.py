"""Plot of the energy balance of a torque-driven motor run-up (tests/physics/energy_balance.rs).

Run:  HGR_ENERGY_CSV=out/energy.csv cargo test --release --test physics energy_balance
      .venv/bin/python -m fmu_scripts.energy_plot out/energy.csv docs/energy_balance.png
"""

import sys

import numpy as np


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 2:
        print(__doc__)
        return 2
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    d = np.genfromtxt(argv[0], delimiter=",", names=True)
    t = d["time_s"]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True,
                                 gridspec_kw=dict(height_ratios=[2, 1]))
    a1.plot(t, d["net_work_J"] / 1e3, lw=2.5, label="work in − work out")
    a1.plot(t, (d["kinetic_J"] + d["strain_J"] + d["dissipated_J"]) / 1e3, "--",
            label="Δ kinetic + Δ strain + dissipated")
    a1.plot(t, d["kinetic_J"] / 1e3, lw=0.8, label="Δ kinetic")
    a1.set(ylabel="energy [kJ]",
           title=f"Motor run-up {d['speed_rpm'][0]:.0f} → {d['speed_rpm'][-1]:.0f} rpm, "
                 "torque-driven rotor")
    a1.legend()
    rel = d["residual_J"] / np.maximum(np.abs(d["net_work_J"]), 1e-9)
    a2.plot(t, rel)
    a2.set(xlabel="t [s]", ylabel="residual / net work")
    fig.tight_layout()
    fig.savefig(argv[1], dpi=120)
    print(f"wrote {argv[1]}; final residual {rel[-1]:+.2e} of the net work")
    return 0


if __name__ == "__main__":
    sys.exit(main())
