"""Plots and summary rows of the steady-state harmonic response (docs/model.md#harmonic-response).

The CSV files come from `cargo run --release --bin harmonic_response [DIR]` (default
out/rotordynamics): unbalance_response.csv, deflected_shape.csv, frf.csv, mesh_response.csv.
Amplitudes in m (rad for θx, per N·m in the FRF; per m of transmission error in the mesh
response), phases in rad of Re(X e^{iωt}), t = 0 at driver angle 0.

    from fmu_scripts.hgr import harmonic_plots
    files = harmonic_plots.plot("out/rotordynamics", "out/rotordynamics")
    rows = harmonic_plots.summary("out/rotordynamics")   # [(label, value), ...]
"""

from __future__ import annotations

import csv
import pathlib

import numpy as np

GEAR_NODES = {"gear1": 5, "gear2": 14}


def _read(path):
    """A CSV as a dict of columns: numbers as float arrays, text as lists."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    cols = {}
    for k in rows[0]:
        vals = [r[k] for r in rows]
        try:
            cols[k] = np.array([float(v) for v in vals])
        except ValueError:
            cols[k] = vals
    return cols


def _select(cols, **match):
    keep = np.ones(len(next(iter(cols.values()))), dtype=bool)
    for k, v in match.items():
        keep &= np.array([x == v for x in cols[k]])
    return {k: (np.asarray(c)[keep] if isinstance(c, np.ndarray) else [x for x, m in zip(c, keep) if m])
            for k, c in cols.items()}


def _unbalance(csv_dir, excitation, node):
    return _select(_read(pathlib.Path(csv_dir) / "unbalance_response.csv"),
                   excitation=excitation, node=float(node))


def _peaks(speed, amp, count=3):
    """The `count` largest local maxima of amp(speed), by amplitude: (speed, amp)."""
    i = [k for k in range(1, len(amp) - 1) if amp[k] >= amp[k - 1] and amp[k] > amp[k + 1]]
    i = sorted(i, key=lambda k: -amp[k])[:count]
    return sorted((speed[k], amp[k]) for k in i)


def summary(csv_dir):
    """Rows (label, value) for a report: the speeds and major semi-axes of the largest peaks
    of the unbalance response of each gear node to each excitation, 0–12,000 rpm."""
    rows = []
    for exc in ("gear1", "gear2"):
        for gear, node in GEAR_NODES.items():
            u = _unbalance(csv_dir, exc, node)
            for rpm, a in _peaks(u["speed_rpm"], u["major"]):
                rows.append((f"unbalance {exc} → {gear} (node {node}): peak at {rpm:.0f} rpm",
                             f"{a * 1e6:.1f} µm (major semi-axis)"))
    return rows


def plot(csv_dir, out_dir):
    """Write bode.png, polar.png, deflected_shape.png, frf.png and mesh_response.png into
    out_dir; return their paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    csv_dir, out_dir = pathlib.Path(csv_dir), pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    files = []

    def save(fig, name):
        fig.tight_layout()
        files.append(out_dir / name)
        fig.savefig(files[-1], dpi=110)
        plt.close(fig)

    # Bode: amplitude and phase of y, z at both gear nodes, per excitation.
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    for col, exc in enumerate(("gear1", "gear2")):
        for gear, node in GEAR_NODES.items():
            u = _unbalance(csv_dir, exc, node)
            for comp, ls in (("y", "-"), ("z", "--")):
                axes[0, col].semilogy(u["speed_rpm"], np.maximum(u[f"amp_{comp}"], 1e-12) * 1e6, ls,
                                      label=f"{gear} {comp}")
                axes[1, col].plot(u["speed_rpm"], np.degrees(np.unwrap(u[f"phase_{comp}"])), ls,
                                  label=f"{gear} {comp}")
        axes[0, col].set_title(f"unbalance of {exc} ({'1X' if exc == 'gear1' else '|r2|·1X'})")
        axes[0, col].set_ylabel("amplitude [µm]")
        axes[1, col].set_ylabel("phase [deg]")
        axes[1, col].set_xlabel("driver speed [rpm]")
        for a in axes[:, col]:
            a.grid(True, which="both", alpha=0.3)
            a.legend(fontsize=8)
    save(fig, "bode.png")

    # Polar: the y and z phasors of gear 1 against speed (Nyquist-style).
    fig, axes = plt.subplots(1, 2, figsize=(10, 5), subplot_kw={"projection": "polar"})
    for ax, exc in zip(axes, ("gear1", "gear2")):
        for gear, node in GEAR_NODES.items():
            u = _unbalance(csv_dir, exc, node)
            ax.plot(u["phase_y"], u["amp_y"] * 1e6, ".-", ms=2, lw=0.7, label=f"{gear} y")
        ax.set_title(f"unbalance of {exc}: Y [µm]", fontsize=10)
        ax.legend(fontsize=8, loc="lower left")
    save(fig, "polar.png")

    # Deflected shape: amplitude of y and z along both shafts at the speed of the file.
    d = _read(csv_dir / "deflected_shape.csv")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=False)
    for ax, exc in zip(axes, ("gear1", "gear2")):
        for shaft in (1.0, 2.0):
            s = _select(d, excitation=exc, shaft=shaft)
            ax.plot(s["x"], s["amp_y"] * 1e6, "o-", ms=3, label=f"shaft {int(shaft)} |y|")
            ax.plot(s["x"], s["amp_z"] * 1e6, "s--", ms=3, label=f"shaft {int(shaft)} |z|")
        ax.set_title(f"deflected shape at {d['speed_rpm'][0]:.0f} rpm, unbalance of {exc}", fontsize=10)
        ax.set_xlabel("axial position along the shaft [m]")
        ax.set_ylabel("amplitude [µm]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    save(fig, "deflected_shape.png")

    # FRF: drive torque at node 1 -> gear 1 y, z, θx.
    f = _read(csv_dir / "frf.csv")
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    for name, label in (("gear1_y", "y [m/(N·m)]"), ("gear1_z", "z [m/(N·m)]"),
                        ("gear1_thx", "θx [rad/(N·m)]")):
        a1.semilogy(f["frequency_hz"], f[f"amp_{name}"], label=label)
        a2.plot(f["frequency_hz"], np.degrees(f[f"phase_{name}"]), lw=0.7, label=label)
    a1.set_title("FRF: torque at node 1 θx → gear 1, driver at 10,000 rpm")
    a1.set_ylabel("|H|")
    a2.set_ylabel("phase [deg]")
    a2.set_xlabel("frequency [Hz]")
    for a in (a1, a2):
        a.grid(True, which="both", alpha=0.3)
        a.legend(fontsize=8)
    save(fig, "frf.png")

    # Mesh-frequency response per unit transmission error.
    m = _read(csv_dir / "mesh_response.csv")
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    a1.semilogy(m["speed_rpm"][1:], m["force_amp"][1:])
    a1.set_ylabel("tooth force per unit TE [N/m]")
    a1.set_title("response to a unit transmission error at the mesh frequency z1·Ω")
    for name in ("gear1_y", "gear1_z", "gear2_y", "gear2_z"):
        a2.semilogy(m["speed_rpm"][1:], m[f"{name}_amp"][1:], label=name.replace("_", " "))
    a2.set_ylabel("displacement per unit TE [m/m]")
    a2.set_xlabel("driver speed [rpm]")
    for a in (a1, a2):
        a.grid(True, which="both", alpha=0.3)
    a2.legend(fontsize=8)
    save(fig, "mesh_response.png")
    return files
