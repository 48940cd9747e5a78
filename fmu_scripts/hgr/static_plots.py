"""Plots and summary rows of the static analysis and the undamped critical speed map
(docs/model.md#static-analysis), from the CSV files of `cargo run --release --bin
static_analysis [csv_dir]`: static_diagrams.csv, bearing_reactions.csv, ucs_map.csv and
critical_speeds_actual.csv. SI units; speeds in rpm. Matplotlib with the Agg backend, as
fmu_scripts/paper_case.py.
"""

import csv
import math
import os

# The paper's bearings (Table 2) [N/m] and the operating speed [rpm].
ACTUAL_STIFFNESS = {"k_yy": 2e8, "k_zz": 4e8}
OPERATING_RPM = 10_000.0


def _rows(csv_dir, name):
    with open(os.path.join(csv_dir, name)) as fh:
        return list(csv.DictReader(fh))


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def plot(csv_dir, out_dir):
    """Write static_diagrams.png (deflection, shear and bending moment along both shafts in
    the x-y and x-z planes) and ucs_map.png (log-log critical speeds against the bearing
    stiffness) to out_dir; returns their paths."""
    plt = _pyplot()
    os.makedirs(out_dir, exist_ok=True)
    rows = _rows(csv_dir, "static_diagrams.csv")
    fig, axes = plt.subplots(3, 2, figsize=(11, 9), sharex=True)
    panels = [  # (row, quantity, scale, unit label, column per plane)
        (0, "deflection", 1e3, "mm", ("y_m", "z_m")),
        (1, "shear force", 1.0, "N", ("V_y_N", "V_z_N")),
        (2, "bending moment", 1.0, "N·m", ("M_z_Nm", "M_y_Nm")),
    ]
    for shaft, color in (("1", "tab:blue"), ("2", "tab:red")):
        pts = [r for r in rows if r["shaft"] == shaft]
        x = [float(r["x_m"]) for r in pts]
        for row, name, scale, unit, cols in panels:
            for c, (col, plane) in enumerate(zip(cols, ("x–y plane", "x–z plane"))):
                ax = axes[row][c]
                ax.plot(x, [scale * float(r[col]) for r in pts], color=color, marker=".",
                        label=f"shaft {shaft}")
                ax.set_ylabel(f"{name} {col.rsplit('_', 1)[0]} [{unit}]")
                if row == 0:
                    ax.set_title(plane)
                ax.grid(True, lw=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("x from the shaft's first node [m]")
    axes[0][0].legend()
    fig.suptitle("Static diagrams, paper case, 126 N·m, mean mesh (resultants on the +x face)")
    fig.tight_layout()
    diagrams = os.path.join(out_dir, "static_diagrams.png")
    fig.savefig(diagrams, dpi=120)
    plt.close(fig)

    ucs = _rows(csv_dir, "ucs_map.csv")
    fig, ax = plt.subplots(figsize=(8, 6))
    # Markers only: the mode index is not a branch (a mode near the torsional ones can be
    # classed lateral at one stiffness and not at the next), so lines by index would jump.
    for p in ucs:
        marker, color = {"Forward": ("^", "tab:red"), "Backward": ("v", "tab:blue")}.get(
            p["whirl"], ("o", "tab:green"))
        ax.loglog(float(p["k_b_N_per_m"]), float(p["speed_rpm"]), marker, color=color, ms=3)
    for (name, k), style in zip(ACTUAL_STIFFNESS.items(), ("--", ":")):
        ax.axvline(k, color="k", ls=style, lw=1, label=f"{name} = {k:.0e} N/m")
    ax.axhline(OPERATING_RPM, color="tab:orange", lw=1, label="10,000 rpm")
    ax.set_xlabel("bearing stiffness k_b [N/m] (isotropic)")
    ax.set_ylabel("synchronous critical speed [rpm]")
    ax.set_title("Undamped critical speed map (▲ forward, ▼ backward whirl)")
    ax.legend(loc="upper left")
    ax.grid(True, which="both", lw=0.3)
    fig.tight_layout()
    ucs_png = os.path.join(out_dir, "ucs_map.png")
    fig.savefig(ucs_png, dpi=120)
    plt.close(fig)
    return [diagrams, ucs_png]


def summary(csv_dir):
    """(label, value) rows: the support reactions, the largest bending moment and the
    synchronous critical speeds with the paper's bearings."""
    out = []
    for r in _rows(csv_dir, "bearing_reactions.csv"):
        if r["item"].startswith("bearing"):
            fy, fz = float(r["F_y_N"]), float(r["F_z_N"])
            out.append((f"{r['item']} (node {r['node']}) reaction F_y, F_z, |F|",
                        f"{fy:.1f} N, {fz:.1f} N, {math.hypot(fy, fz):.1f} N"))
        elif r["item"].startswith("axial stop"):
            out.append((f"{r['item']} (node {r['node']}) reaction F_x", f"{float(r['F_x_N']):.1f} N"))
        elif r["item"] == "load coupling":
            out.append((f"load coupling (node {r['node']}) torque M_x",
                        f"{float(r['M_x_Nm']):.2f} N·m"))
    rows = _rows(csv_dir, "static_diagrams.csv")
    peak = max(rows, key=lambda r: math.hypot(float(r["M_y_Nm"]), float(r["M_z_Nm"])))
    m = math.hypot(float(peak["M_y_Nm"]), float(peak["M_z_Nm"]))
    out.append(("largest bending moment |M|",
                f"{m:.1f} N·m (shaft {peak['shaft']}, node {peak['node']}, x = {float(peak['x_m']):.3f} m)"))
    crit = [r for r in _rows(csv_dir, "critical_speeds_actual.csv") if r["kind"] == "Lateral"]
    below = [r for r in crit if float(r["speed_rpm"]) <= 2 * OPERATING_RPM]
    out.append(("lateral synchronous critical speeds, paper bearings (k_yy 2e8, k_zz 4e8 N/m)",
                ", ".join(f"{float(r['speed_rpm']):.0f} rpm ({r['whirl'][0]})" for r in below)))
    return out
