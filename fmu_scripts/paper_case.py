"""The paper's case through the FMU (Huang et al., Symmetry 18 (2026) 624, Figs. 4-7).

Brings target/fmu/HelicalGearRotor.fmu up to date (or uses $HGR_FMU), drives it with fmpy
and writes to out/:
  fig4_displacement.png  y, z bending and θx torsion of gear 1: time history and spectrum
  fig5_orbit.png         gear-1 orbit in the Y-Z plane, whole and zoomed on the steady state
  fig6_ripple.png        32 Hz torque ripple: y response and spectrum with 1X, 1X ± 32 Hz
  fig7_stress.png        von Mises, twin-shear, UST and Tresca maxima against the yield
  compare_mesh.png       time-varying vs constant mean mesh stiffness
  compare_unbalance.png  dynamic eccentric element vs constant rotating force
  campbell.png           Campbell diagram with the 1X and mesh-frequency lines
  fig8_tooth_stress.png  ISO 6336 contact and root stresses and their safety factors
  fig9_contact_loss.png  light load with backlash: tooth force, its spectrum, mesh.contact
  paper_summary.md       the key numbers
Four runs of `--horizon` s each (default 8 s; 1 s with --short), and a light-load run with
backlash (LIGHT) of at most 1 s. Steady values are taken
over the last 2 s (the second half of runs shorter than 4 s): the free vibrations that the
start sets off at the natural frequencies decay with the Rayleigh rate, ≈ 0.8 1/s below
30 Hz, and the summary lists what is left of them in that window.
Usage: python -m fmu_scripts.paper_case [--short] [--horizon S] [--out DIR]
"""

import argparse
import csv
import os
import subprocess
import time

import numpy as np
from tqdm import tqdm

from fmu_scripts.hgr.fmu import ROOT, Unpacked, rotor_fmu
from fmu_scripts.hgr.spectrum import amplitude_spectrum, line_amplitude
from fmu_scripts.hgr.variables import (BENDING, CALCULATED, CONTACT, DYNAMIC, FATIGUE, GEAR1, MESH,
                                       MODAL, ROOT_STRESS, SAFETY, SPEED_RPM, STRESS, TORQUE, Z1,
                                       Z2)

F1X = SPEED_RPM / 60.0  # gear-1 rotation [Hz]
F2X = F1X * Z1 / Z2     # gear-2 rotation [Hz]
F_MESH = Z1 * F1X
RIPPLE_HZ = 32.0
DT_OUT = 1e-4  # output interval [s]
# The light-load case: 5 N·m with a 32 Hz ripple of ±0.5 N·m at 3,000 rpm, 20 µm backlash.
LIGHT = {"input_speed": 3000.0, "input_torque": 5.0, "mesh.backlash": 20e-6}
LIGHT_RIPPLE = 0.5


def steady_start(horizon):
    """Start [s] of the steady window: the last 2 s, or the second half of a shorter run."""
    return max(horizon / 2.0, horizon - 2.0)


def run(unpacked, bar, horizon, start_values, outputs, ripple=0.0, torque=TORQUE):
    """One Co-Simulation run of horizon [s] with outputs every DT_OUT; ripple [N·m] adds a
    RIPPLE_HZ sine to input_torque (torque [N·m]). Advances bar by the simulated time;
    returns fmpy's structured result array."""
    signal = None
    if ripple:
        t = np.arange(0.0, horizon + DT_OUT, DT_OUT / 4)
        signal = np.array(list(zip(t, torque + ripple * np.sin(2 * np.pi * RIPPLE_HZ * t))),
                          dtype=[("time", np.float64), ("input_torque", np.float64)])
    done = bar.n

    def step_finished(t, _recorder):
        bar.update(done + t - bar.n)
        return True

    with unpacked.instance("paper_case") as fmu:
        return unpacked.simulate(fmu, start_time=0.0, stop_time=horizon,
                                 output_interval=DT_OUT, start_values=start_values,
                                 input=signal, output=outputs, step_finished=step_finished)


def calculated_parameters(unpacked):
    """The calculated parameters (CALCULATED) after initialization with the defaults."""
    with unpacked.instance("calc") as fmu:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        values = dict(zip(CALCULATED, fmu.getReal([unpacked.vr[n] for n in CALCULATED])))
        fmu.terminate()
    return values


def gear1_lines(res, sel, calc):
    """Amplitudes [m] of gear 1's lines in y and z over the samples sel: 1X, gear 2's
    rotation, 2X, the mesh frequency and the natural frequencies modal.f1..f10 (the free
    vibrations of the start). Rows (label, f [Hz], y amplitude, z amplitude)."""
    lines = [("1X", F1X), ("gear 2 rotation, 1X·z1/z2", F2X), ("2X", 2 * F1X),
             ("mesh", F_MESH)] + [(n, calc[n]) for n in MODAL]
    return [(label, f, *(line_amplitude(res[n][sel], DT_OUT, f) for n in ("gear1.y", "gear1.z")))
            for label, f in lines]


def largest_free_vibration(res, t, t0, table):
    """The largest natural-frequency line of table (gear1_lines over t >= t0) in gear1.y or
    gear1.z: its label, frequency f [Hz], signal, amplitude [m] over the window and over its
    first and second halves (t_half [s] between them), and that signal's 1X amplitude [m]."""
    col = {"gear1.y": 2, "gear1.z": 3}
    row, sig = max(((row, n) for row in table if row[0] in MODAL for n in col),
                   key=lambda item: item[0][col[item[1]]])
    t_half = (t0 + t[-1]) / 2.0
    halves = [line_amplitude(res[sig][sel], DT_OUT, row[1])
              for sel in ((t >= t0) & (t < t_half), t >= t_half)]
    return {"label": row[0], "f": row[1], "signal": sig, "amplitude": row[col[sig]],
            "halves": halves, "t_half": t_half, "1X": table[0][col[sig]]}


def campbell(out_dir):
    """Campbell data from the library (cargo run --bin campbell) and its plot."""
    import matplotlib.pyplot as plt

    subprocess.run(["cargo", "run", "--release", "--quiet", "--bin", "campbell"], cwd=ROOT,
                   check=True, stdout=subprocess.DEVNULL)
    with open(ROOT / "out/campbell.csv") as fh:
        rows = list(csv.DictReader(fh))
    with open(ROOT / "out/critical_speeds.csv") as fh:
        crit = list(csv.DictReader(fh))
    fig, ax = plt.subplots(figsize=(8, 6))
    modes = sorted({int(r["mode"]) for r in rows})
    for m in modes:
        pts = [r for r in rows if int(r["mode"]) == m]
        ax.plot([float(p["speed_rpm"]) for p in pts], [float(p["frequency_hz"]) for p in pts],
                color="0.5", lw=0.8)
        for p in pts:
            style = {"Forward": ("^", "tab:red"), "Backward": ("v", "tab:blue")}.get(
                p["whirl"], ("o", "tab:green"))
            ax.plot(float(p["speed_rpm"]), float(p["frequency_hz"]), style[0], color=style[1], ms=3)
    rpm = np.linspace(0, 12_000, 100)
    ax.plot(rpm, rpm / 60, "k-", label="1X")
    ax.plot(rpm, Z1 * rpm / 60, "k--", label=f"mesh ({Z1}X)")
    for c in crit:
        if c["excitation"] == "1X":
            ax.plot(float(c["speed_rpm"]), float(c["frequency_hz"]), "ks", mfc="none", ms=7)
    ax.set_ylim(0, 600)
    ax.set_xlabel("driver speed [rpm]")
    ax.set_ylabel("frequency [Hz]")
    ax.set_title("Campbell diagram (mean mesh; ▲ forward, ▼ backward, ● torsion/axial; □ 1X critical)")
    ax.legend(loc="upper left")
    fig.savefig(os.path.join(out_dir, "campbell.png"), dpi=120)
    plt.close(fig)
    return [c for c in crit if c["excitation"] == "1X"]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--short", action="store_true", help="1 s runs (CI)")
    parser.add_argument("--horizon", type=float, default=None,
                        help="simulated time per run [s] (default 8)")
    parser.add_argument("--out", default=str(ROOT / "out"))
    args = parser.parse_args(argv)
    horizon = args.horizon or (1.0 if args.short else 8.0)
    t_steady = steady_start(horizon)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(args.out, exist_ok=True)
    started = time.monotonic()
    base = {"input_speed": SPEED_RPM, "input_torque": TORQUE}
    with Unpacked(rotor_fmu(build=True)) as fmu, \
            tqdm(total=4 * horizon + min(horizon, 1.0), desc="paper case", dynamic_ncols=True,
                 bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.2f}/{total:.2f} s "
                            "simulated [{elapsed}<{remaining}]") as bar:
        res = run(fmu, bar, horizon, base,
                  GEAR1 + MESH + STRESS + [SAFETY, FATIGUE] + CONTACT + ROOT_STRESS + BENDING
                  + [DYNAMIC])
        res_cm = run(fmu, bar, horizon, dict(base, **{"mesh.model": 0}), GEAR1 + MESH)
        res_cf = run(fmu, bar, horizon, dict(base, **{"unbalance.model": 1}), GEAR1)
        res_rp = run(fmu, bar, horizon, base, GEAR1, ripple=0.1 * TORQUE)
        res_ll = run(fmu, bar, min(horizon, 1.0), LIGHT, MESH + ["mesh.contact"],
                     ripple=LIGHT_RIPPLE, torque=LIGHT["input_torque"])
        calc = calculated_parameters(fmu)
    t = res["time"]
    steady = t >= t_steady

    # Fig. 4: displacement responses and spectra.
    fig, axes = plt.subplots(3, 2, figsize=(11, 9))
    for row, (name, unit, scale) in enumerate([("gear1.y", "mm", 1e3), ("gear1.z", "mm", 1e3),
                                               ("gear1.theta_x", "mrad", 1e3)]):
        axes[row, 0].plot(t, res[name] * scale, lw=0.6)
        axes[row, 0].set_ylabel(f"{name} [{unit}]")
        f, a = amplitude_spectrum(res[name][steady], DT_OUT)
        axes[row, 1].semilogy(f, a * scale + 1e-12, lw=0.6)
        axes[row, 1].set_xlim(0, 3200)
        for x in (F1X, F_MESH):
            axes[row, 1].axvline(x, color="r", lw=0.5, ls=":")
    axes[2, 0].set_xlabel("time [s]")
    axes[2, 1].set_xlabel(f"frequency [Hz] (t ≥ {t_steady:g} s; dotted: 1X, mesh)")
    fig.suptitle("Fig. 4 - gear-1 response, time-varying mesh stiffness, 10,000 rpm, 126 N·m")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "fig4_displacement.png"), dpi=110)
    plt.close(fig)

    # Fig. 5: orbit.
    fig, axes = plt.subplots(1, 2, figsize=(11, 5))
    axes[0].plot(res["gear1.y"] * 1e3, res["gear1.z"] * 1e3, lw=0.4)
    sel = t >= horizon - 0.05
    axes[1].plot(res["gear1.y"][sel] * 1e3, res["gear1.z"][sel] * 1e3, lw=0.6)
    for ax, title in zip(axes, ["whole run", "last 50 ms (steady state)"]):
        ax.set_xlabel("y [mm]")
        ax.set_ylabel("z [mm]")
        ax.set_title(title)
        ax.set_aspect("equal", adjustable="datalim")
    fig.suptitle("Fig. 5 - gear-1 orbit in the Y-Z plane")
    fig.savefig(os.path.join(args.out, "fig5_orbit.png"), dpi=110)
    plt.close(fig)

    # Fig. 6: 32 Hz torque ripple.
    steady_rp = res_rp["time"] >= t_steady
    f_rp, a_rp = amplitude_spectrum(res_rp["gear1.y"][steady_rp], DT_OUT)
    f_b, a_b = amplitude_spectrum(res["gear1.y"][steady], DT_OUT)
    fig, axes = plt.subplots(2, 1, figsize=(10, 8))
    axes[0].plot(res_rp["time"], res_rp["gear1.y"] * 1e3, lw=0.5)
    axes[0].set_xlabel("time [s]")
    axes[0].set_ylabel("gear1.y [mm]")
    axes[1].semilogy(f_rp, a_rp * 1e3 + 1e-12, lw=0.7, label="with 32 Hz ripple (±12.6 N·m)")
    axes[1].semilogy(f_b, a_b * 1e3 + 1e-12, lw=0.7, alpha=0.6, label="constant torque")
    for x, lab in [(F1X - RIPPLE_HZ, "1X − 32"), (F1X, "1X"), (F1X + RIPPLE_HZ, "1X + 32")]:
        axes[1].axvline(x, color="r", lw=0.6, ls=":")
        axes[1].text(x, axes[1].get_ylim()[1], f" {lab}\n {x:.2f} Hz", fontsize=8, va="top")
    axes[1].set_xlim(80, 260)
    axes[1].set_xlabel("frequency [Hz]")
    axes[1].set_ylabel("amplitude [mm]")
    axes[1].legend(loc="lower left")
    fig.suptitle("Fig. 6 - bending response under a 32 Hz torsional excitation")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "fig6_ripple.png"), dpi=110)
    plt.close(fig)

    # Fig. 7: stresses.
    yield_mpa = 835.0
    fig, axes = plt.subplots(2, 1, figsize=(10, 8))
    zoom = t >= horizon - 0.02
    for name in STRESS:
        axes[0].plot(t, res[name] / 1e6, lw=0.6, label=name)
        axes[1].plot(t[zoom], res[name][zoom] / 1e6, lw=0.9, label=name)
    axes[0].axhline(yield_mpa, color="k", ls="--", label="yield 835 MPa")
    axes[0].set_ylim(0, 900)
    axes[0].legend(loc="lower right", ncol=2, fontsize=8)
    axes[1].set_title("last 20 ms")
    for ax in axes:
        ax.set_xlabel("time [s]")
        ax.set_ylabel("stress [MPa]")
    fig.suptitle("Fig. 7 - dynamic stress maxima over both shafts")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "fig7_stress.png"), dpi=110)
    plt.close(fig)

    # Comparisons.
    steady_cm = res_cm["time"] >= t_steady
    f_m, a_m = amplitude_spectrum(res["mesh.force"][steady], DT_OUT)
    f_c, a_c = amplitude_spectrum(res_cm["mesh.force"][steady_cm], DT_OUT)
    fig, axes = plt.subplots(2, 1, figsize=(10, 8))
    axes[0].plot(t, res["mesh.stiffness"], lw=0.5, label="time-varying")
    axes[0].plot(res_cm["time"], res_cm["mesh.stiffness"], lw=0.8, label="constant mean")
    axes[0].set_xlim(horizon - 2e-3, horizon)
    axes[0].set_ylabel("mesh stiffness [N/m]")
    axes[0].legend()
    axes[1].semilogy(f_m, a_m + 1e-9, lw=0.6, label="time-varying")
    axes[1].semilogy(f_c, a_c + 1e-9, lw=0.6, label="constant mean")
    axes[1].axvline(F_MESH, color="r", ls=":", lw=0.6)
    axes[1].set_xlim(0, 3200)
    axes[1].set_xlabel("frequency [Hz]")
    axes[1].set_ylabel("dynamic mesh force [N]")
    axes[1].legend()
    fig.suptitle("Time-varying vs constant mesh stiffness")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "compare_mesh.png"), dpi=110)
    plt.close(fig)

    steady_cf = res_cf["time"] >= t_steady
    f_cf, a_cf = amplitude_spectrum(res_cf["gear1.y"][steady_cf], DT_OUT)
    fig, axes = plt.subplots(2, 1, figsize=(10, 8))
    axes[0].semilogy(f_b, a_b * 1e3 + 1e-12, lw=0.6, label="dynamic eccentric element")
    axes[0].semilogy(f_cf, a_cf * 1e3 + 1e-12, lw=0.6, label="constant rotating force")
    axes[0].set_xlim(0, 400)
    axes[0].set_xlabel("frequency [Hz]")
    axes[0].set_ylabel("gear1.y amplitude [mm]")
    axes[0].legend()
    axes[1].plot(t, res["gear1.theta_x"] * 1e3, lw=0.5, label="dynamic eccentric element")
    axes[1].plot(res_cf["time"], res_cf["gear1.theta_x"] * 1e3, lw=0.5, label="constant force")
    axes[1].set_xlabel("time [s]")
    axes[1].set_ylabel("gear1.theta_x [mrad]")
    axes[1].legend()
    fig.suptitle("Dynamic eccentric element vs constant unbalance force")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "compare_unbalance.png"), dpi=110)
    plt.close(fig)

    # Fig. 8: tooth stresses and safety factors (ISO 6336-2/-3, method B).
    fig, axes = plt.subplots(2, 1, figsize=(10, 8), sharex=True)
    for name in [CONTACT[0]] + ROOT_STRESS:
        axes[0].plot(t, res[name] / 1e6, lw=0.5, label=name)
    axes[0].set_ylabel("stress [MPa]")
    axes[0].legend(loc="lower right", fontsize=8)
    for name in [CONTACT[1]] + BENDING:
        axes[1].plot(t, res[name], lw=0.5, label=name)
    axes[1].axhline(1.0, color="k", ls="--", lw=0.7)
    axes[1].set_ylim(0, 5)
    axes[1].set_ylabel("safety factor [-]")
    axes[1].set_xlabel("time [s]")
    axes[1].legend(loc="upper right", fontsize=8)
    fig.suptitle("Tooth contact and root stresses from the dynamic tooth force, 10,000 rpm, 126 N·m")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "fig8_tooth_stress.png"), dpi=110)
    plt.close(fig)

    # Fig. 9: contact loss at a light load with backlash.
    t_ll = res_ll["time"]
    steady_ll = t_ll >= t_ll[-1] / 2.0
    last_ll = t_ll >= t_ll[-1] - 0.05
    f_ll, a_ll = amplitude_spectrum(res_ll["mesh.force"][steady_ll], DT_OUT)
    fig, axes = plt.subplots(3, 1, figsize=(10, 10))
    axes[0].plot(t_ll[last_ll], res_ll["mesh.force"][last_ll], lw=0.6)
    axes[0].set_ylabel("mesh.force [N]")
    axes[0].set_xlabel("time [s] (last 50 ms)")
    axes[1].semilogy(f_ll, a_ll + 1e-9, lw=0.6)
    for x in (LIGHT["input_speed"] / 60.0, Z1 * LIGHT["input_speed"] / 60.0):
        axes[1].axvline(x, color="r", lw=0.5, ls=":")
    axes[1].set_xlim(0, 3000)
    axes[1].set_xlabel("frequency [Hz] (second half; dotted: 1X, mesh)")
    axes[1].set_ylabel("tooth force [N]")
    axes[2].plot(t_ll, res_ll["mesh.contact"], lw=0.5)
    axes[2].set_ylim(-1.05, 1.05)
    axes[2].set_xlabel("time [s]")
    axes[2].set_ylabel("mesh.contact [-]")
    fig.suptitle("Light load with backlash: 5 N·m ± 0.5 N·m at 32 Hz, 3,000 rpm, "
                 "mesh.backlash 20 µm")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "fig9_contact_loss.png"), dpi=110)
    plt.close(fig)

    crit = campbell(args.out)

    def amp(result, sel, name, f):
        return line_amplitude(result[name][sel], DT_OUT, f)

    pp = {n: float(np.ptp(res[n][steady])) for n in GEAR1}
    lines = {
        "mesh line in the tooth force, time-varying [N]": amp(res, steady, "mesh.force", F_MESH),
        "mesh line in the tooth force, constant mean [N]":
            amp(res_cm, steady_cm, "mesh.force", F_MESH),
        "1X − 32 Hz line with ripple [m]": amp(res_rp, steady_rp, "gear1.y", F1X - RIPPLE_HZ),
        "1X − 32 Hz line without ripple [m]": amp(res, steady, "gear1.y", F1X - RIPPLE_HZ),
        "1X + 32 Hz line with ripple [m]": amp(res_rp, steady_rp, "gear1.y", F1X + RIPPLE_HZ),
        "1X + 32 Hz line without ripple [m]": amp(res, steady, "gear1.y", F1X + RIPPLE_HZ),
        "1X line, dynamic element [m]": amp(res, steady, "gear1.y", F1X),
        "1X line, constant force [m]": amp(res_cf, steady_cf, "gear1.y", F1X),
    }
    table = gear1_lines(res, steady, calc)
    fv = largest_free_vibration(res, t, t_steady, table)
    (a1, a2), t_half = fv["halves"], fv["t_half"]
    wall = time.monotonic() - started
    path = os.path.join(args.out, "paper_summary.md")
    with open(path, "w") as fh:
        fh.write("# Paper case through the FMU (10,000 rpm, 126 N·m)\n\n")
        fh.write(f"Four runs of {horizon:g} s; wall time {wall:.1f} s. Steady values over "
                 f"{t_steady:g}–{horizon:g} s. That window still holds free vibrations of "
                 f"the start at the natural frequencies (the table of lines below); the "
                 f"largest, {fv['label']} = {fv['f']:.2f} Hz in {fv['signal']}, has "
                 f"{fv['amplitude'] * 1e3:.4f} mm ({100 * fv['amplitude'] / fv['1X']:.1f} % "
                 f"of the 1X line there) and decays from {a1 * 1e3:.4f} mm over "
                 f"{t_steady:g}–{t_half:g} s to {a2 * 1e3:.4f} mm over {t_half:g}–{horizon:g} s "
                 f"(time constant {(horizon - t_half) / np.log(a1 / a2):.2f} s). The steady "
                 f"peak-to-peak values are of the whole signal (1X, gear 2's rotation, what "
                 f"is left of the free vibrations); the 1X rows give the 1X whirl alone. Line "
                 f"amplitudes are half the line's peak-to-peak, fitted at the exact "
                 f"frequency (Hann-weighted least squares).\n\n"
                 f"| quantity | value |\n|---|---|\n")
        for k, v in calc.items():
            fh.write(f"| {k} | {v:.6g} |\n")
        fh.write(f"| mesh stiffness min / max over the run [N/m] | "
                 f"{np.min(res['mesh.stiffness']):.6g} / {np.max(res['mesh.stiffness']):.6g} |\n")
        for n in GEAR1:
            fh.write(f"| {n} mean / peak-to-peak (steady) | {np.mean(res[n][steady]):.4g} / "
                     f"{pp[n]:.4g} |\n")
        for n, col in (("gear1.y", 2), ("gear1.z", 3)):
            fh.write(f"| {n} 1X line amplitude / twice it (1X peak-to-peak) [m] | "
                     f"{table[0][col]:.4g} / {2 * table[0][col]:.4g} |\n")
        for n in STRESS:
            fh.write(f"| {n} peak [MPa] | {np.max(res[n]) / 1e6:.1f} |\n")
        fh.write(f"| {SAFETY} min | {np.min(res[SAFETY]):.3f} |\n")
        fh.write(f"| {FATIGUE} min / min (steady) | {np.min(res[FATIGUE]):.3f} / "
                 f"{np.min(res[FATIGUE][steady]):.3f} |\n")
        fh.write(f"| {CONTACT[0]} peak / peak (steady) [MPa] | "
                 f"{np.max(res[CONTACT[0]]) / 1e6:.1f} / "
                 f"{np.max(res[CONTACT[0]][steady]) / 1e6:.1f} |\n")
        fh.write(f"| {CONTACT[1]} min / min (steady) | {np.min(res[CONTACT[1]]):.3f} / "
                 f"{np.min(res[CONTACT[1]][steady]):.3f} |\n")
        for n in ROOT_STRESS:
            fh.write(f"| {n} peak / peak (steady) [MPa] | {np.max(res[n]) / 1e6:.1f} / "
                     f"{np.max(res[n][steady]) / 1e6:.1f} |\n")
        for n in BENDING:
            fh.write(f"| {n} min / min (steady) | {np.min(res[n]):.3f} / "
                     f"{np.min(res[n][steady]):.3f} |\n")
        fh.write(f"| mesh.force min / max (steady) [N] | {np.min(res['mesh.force'][steady]):.1f} / "
                 f"{np.max(res['mesh.force'][steady]):.1f} |\n")
        fh.write(f"| {DYNAMIC} max / max (steady) | {np.max(res[DYNAMIC]):.3f} / "
                 f"{np.max(res[DYNAMIC][steady]):.3f} |\n")
        ll = res_ll["mesh.contact"][steady_ll]
        fh.write(f"| light load with backlash (fig. 9): mesh.contact min / mean, second half | "
                 f"{np.min(ll):.3f} / {np.mean(ll):.3f} |\n")
        fh.write(f"| light load: communication steps with the teeth apart some time | "
                 f"{np.mean(ll < 1.0) * 100:.1f} % |\n")
        fh.write(f"| light load: mesh.force min / max, second half [N] | "
                 f"{np.min(res_ll['mesh.force'][steady_ll]):.1f} / "
                 f"{np.max(res_ll['mesh.force'][steady_ll]):.1f} |\n")
        for k, v in lines.items():
            fh.write(f"| {k} | {v:.4g} |\n")
        fh.write(f"\nGear-1 lines over the steady window {t_steady:g}–{horizon:g} s, "
                 "amplitude [mm]:\n\n| line | f [Hz] | y | z |\n|---|---|---|---|\n")
        for label, f, a_y, a_z in table:
            fh.write(f"| {label} | {f:.2f} | {a_y * 1e3:.4f} | {a_z * 1e3:.4f} |\n")
        fh.write("\n1X critical speeds (library, mean mesh):\n\n")
        for c in crit:
            fh.write(f"- {float(c['speed_rpm']):.0f} rpm: {c['kind']} {c['whirl']} "
                     f"({float(c['frequency_hz']):.2f} Hz)\n")
    with open(path) as fh:
        print(fh.read())
    return {"lines": lines, "calculated": calc, "peak_to_peak": pp, "window": t_steady,
            "gear1_lines": table, "free_vibration": fv}


if __name__ == "__main__":
    main()
