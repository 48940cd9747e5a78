"""The rotordynamic analyses of the paper case beside its time simulation, from the library.

Runs the data binaries (cargo run --bin rotor_modes, harmonic_response, static_analysis)
into out/rotordynamics/ and writes there:
  damped_modes.png      the lowest mode shapes along both shafts (y and z, the phase
                        turned so that the largest lateral amplitude is real)
  campbell_damped.png   the damped Campbell diagram coloured by log decrement, with the 1X
                        and mesh-order (z1 X) lines and their critical speeds
  bode.png, polar.png, deflected_shape.png, frf.png, mesh_response.png
                        the harmonic (frequency-domain) responses (fmu_scripts/hgr/harmonic_plots.py)
  static_diagrams.png, ucs_map.png
                        the static diagrams and the undamped critical speed map
                        (fmu_scripts/hgr/static_plots.py)
  rotordynamics.md      the damped modes at the operating speed, the API 684 table and the
                        other analyses' key numbers
Usage: python -m fmu_scripts.rotordynamics [--out DIR] [--rpm N]
"""

import argparse
import csv
import os
import subprocess

import numpy as np

from fmu_scripts.hgr.fmu import ROOT
from fmu_scripts.hgr.variables import SPEED_RPM, Z1

BINARIES = ["rotor_modes", "harmonic_response", "static_analysis"]


def read(path):
    with open(path) as fh:
        return list(csv.DictReader(fh))


def run_binaries(out_dir, rpm):
    for name in BINARIES:
        args = [out_dir, str(rpm)] if name == "rotor_modes" else [out_dir]
        subprocess.run(["cargo", "run", "--release", "--quiet", "--bin", name, "--"] + args,
                       cwd=ROOT, check=True, stdout=subprocess.DEVNULL)


def plot_mode_shapes(out_dir, plt):
    rows = read(os.path.join(out_dir, "mode_shapes.csv"))
    modes = read(os.path.join(out_dir, "damped_modes.csv"))
    count = max(int(r["mode"]) for r in rows)
    fig, axes = plt.subplots((count + 1) // 2, 2, figsize=(12, 2.4 * ((count + 1) // 2)),
                             sharex=True)
    for m, ax in zip(range(1, count + 1), axes.flat):
        info = modes[m - 1]
        for shaft, ls in (("1", "-"), ("2", "--")):
            pts = [r for r in rows if r["mode"] == str(m) and r["shaft"] == shaft]
            x = [float(p["x_m"]) for p in pts]
            ax.plot(x, [float(p["y_re"]) for p in pts], ls, color="tab:blue",
                    label=f"y, shaft {shaft}")
            ax.plot(x, [float(p["z_re"]) for p in pts], ls, color="tab:orange",
                    label=f"z, shaft {shaft}")
        ax.set_title(f"mode {m}: {float(info['frequency_hz']):.2f} Hz, {info['kind']} "
                     f"{info['whirl']}, ζ {float(info['damping_ratio']):.4f}", fontsize=9)
        ax.axhline(0.0, color="0.7", lw=0.5)
    axes.flat[0].legend(fontsize=7, ncol=2)
    for ax in axes[-1]:
        ax.set_xlabel("position along the shaft [m]")
    fig.suptitle("Damped mode shapes at the operating speed (Re y, Re z; torsional and axial "
                 "modes move little laterally)")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "damped_modes.png"), dpi=110)
    plt.close(fig)


def plot_campbell(out_dir, plt):
    rows = read(os.path.join(out_dir, "campbell_damped.csv"))
    crit = read(os.path.join(out_dir, "api684.csv"))
    fig, ax = plt.subplots(figsize=(9, 6))
    speeds = np.array([float(r["speed_rpm"]) for r in rows])
    freqs = np.array([float(r["frequency_hz"]) for r in rows])
    logdec = np.array([float(r["log_decrement"]) for r in rows])
    for m in sorted({r["mode"] for r in rows}, key=int):
        sel = np.array([r["mode"] == m for r in rows])
        ax.plot(speeds[sel], freqs[sel], color="0.75", lw=0.6, zorder=1)
    sc = ax.scatter(speeds, freqs, c=logdec, cmap="viridis_r", s=12, zorder=2)
    fig.colorbar(sc, ax=ax, label="log decrement [-]")
    rpm = np.linspace(0, speeds.max(), 100)
    ax.plot(rpm, rpm / 60, "k-", lw=0.8, label="1X")
    ax.plot(rpm, Z1 * rpm / 60, "k--", lw=0.8, label=f"mesh ({Z1}X)")
    for c, marker in (("1X", "s"), ("mesh", "D")):
        pts = [r for r in crit if r["excitation"] == c]
        ax.plot([float(p["critical_rpm"]) for p in pts], [float(p["frequency_hz"]) for p in pts],
                marker, color="tab:red", mfc="none", ms=7, ls="none",
                label=f"{c} critical speeds")
    ax.axvline(SPEED_RPM, color="tab:red", lw=0.6, ls=":", label="operating speed")
    ax.set_ylim(0, 450)
    ax.set_xlabel("driver speed [rpm]")
    ax.set_ylabel("damped natural frequency [Hz]")
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("Damped Campbell diagram (mean mesh), coloured by log decrement")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "campbell_damped.png"), dpi=110)
    plt.close(fig)


def summary(out_dir, rpm, extra):
    modes = read(os.path.join(out_dir, "damped_modes.csv"))
    api = read(os.path.join(out_dir, "api684.csv"))
    with open(os.path.join(out_dir, "rotordynamics.md"), "w") as fh:
        fh.write(f"# Rotordynamics of the paper case (library, mean mesh, {rpm:g} rpm)\n\n")
        fh.write("## Damped modes at the operating speed\n\n"
                 "| mode | f [Hz] | ζ | log dec | kind | whirl |\n|---|---|---|---|---|---|\n")
        for m in modes:
            fh.write(f"| {m['mode']} | {float(m['frequency_hz']):.3f} | "
                     f"{float(m['damping_ratio']):.5f} | {float(m['log_decrement']):.4f} | "
                     f"{m['kind']} | {m['whirl']} |\n")
        fh.write(f"\n## API 684 separation margins (operating speed {rpm:g} rpm; "
                 "AF = 1/(2ζ) of the damped mode at each critical speed; lateral modes "
                 "judged)\n\n| excitation | N_c [rpm] | f [Hz] | kind | whirl | AF | position | "
                 "SM [%] | SM required [%] | pass |\n|---|---|---|---|---|---|---|---|---|---|\n")
        for r in api:
            fh.write(f"| {r['excitation']} | {float(r['critical_rpm']):.0f} | "
                     f"{float(r['frequency_hz']):.2f} | {r['kind']} | {r['whirl']} | "
                     f"{float(r['amplification']):.1f} | {r['position']} | "
                     f"{float(r['margin_pct']):.1f} | {r['required_pct']} | {r['pass']} |\n")
        for title, rows in extra:
            fh.write(f"\n## {title}\n\n| quantity | value |\n|---|---|\n")
            for label, value in rows:
                fh.write(f"| {label} | {value} |\n")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "out" / "rotordynamics"))
    parser.add_argument("--rpm", type=float, default=SPEED_RPM, help="operating speed [rpm]")
    args = parser.parse_args(argv)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from fmu_scripts.hgr import harmonic_plots, static_plots

    os.makedirs(args.out, exist_ok=True)
    run_binaries(args.out, args.rpm)
    plot_mode_shapes(args.out, plt)
    plot_campbell(args.out, plt)
    harmonic_plots.plot(args.out, args.out)
    static_plots.plot(args.out, args.out)
    summary(args.out, args.rpm, [("Unbalance response (harmonic solution)",
                                  harmonic_plots.summary(args.out)),
                                 ("Static analysis and critical speed map",
                                  static_plots.summary(args.out))])
    print(open(os.path.join(args.out, "rotordynamics.md")).read())


if __name__ == "__main__":
    main()
