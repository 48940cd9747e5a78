"""Two-way co-simulation of the DC motor FMU (DcMotorPI) and the rotor FMU (HelicalGearRotor).

Run:  .venv/bin/python -m fmu_scripts.cosim_motor [--short] [--out out/cosim]
from the repository root (builds target/fmu/HelicalGearRotor.fmu and DcMotorPI.fmu when
missing; $HGR_FMU selects another rotor FMU).

The rotor runs torque-driven (drive.mode = 1): the train's rotation is the rotor's state,
driven by the motor's torque and braked by the driven machine. The motor's own rotor
inertia J_m sits at the rotor's node 1 (drive.inertia = motor.J) and the motor takes its
speed from the rotor (motor.speed_input = 1), so each inertia is in one place and the motor
feels the whole train. Fixed communication step h (default 1e-4 s), Jacobi exchange:
  motor.torque            -> rotor.input_torque   [N.m]   shaft torque k_t i - b w at node 1
  rotor.drive.speed       -> motor.shaft_speed    [rpm]   the motor's speed is the rotor's
  T_L(rotor.load.speed)   -> rotor.load_torque    [N.m]   the driven machine's load law
The load law is a fan/pump T_L = T_L,nom (n_L / n_L,nom)^2 with T_L,nom = 126 N.m z2/z1 at
the paper's driven speed 10,000 z1/z2 rpm, plus a load step; the driven machine has
J_L = 0.3 kg.m2 (load.inertia). The automatic solver.dt follows the speed.

Scenario (full, 3.2 s): set-point 0 -> 2500 rpm in 1.2 s (slowly through the first lateral
critical speeds, 863 / 1220 / 1750 rpm), 2500 -> 10,000 rpm in 0.8 s, hold; +25 % load
step at 2.6 s. --short (CI, 1.6 s): 0 -> 2500 rpm in 1.2 s, hold, load step at 1.35 s.
Plots and summary.json go to --out.
"""

import argparse
import json
import pathlib
import sys
import time

import numpy as np

from fmu_scripts.hgr.fmu import ROOT, Unpacked, motor_fmu, rotor_fmu
from fmu_scripts.hgr.variables import SPEED_RPM as N_NOM
from fmu_scripts.hgr.variables import TORQUE as T_NOM
from fmu_scripts.hgr.variables import Z1, Z2

CRITICAL_RPM = (863.0, 1220.0, 1750.0)
J_MOTOR = 0.02  # the motor's own rotor inertia [kg.m2] (motor.J and the rotor's drive.inertia)
J_LOAD = 0.3    # the driven machine's inertia [kg.m2] (load.inertia)
T_LOAD_NOM = T_NOM * Z2 / Z1  # load torque at the nominal driven speed [N.m]
N_LOAD_NOM = N_NOM * Z1 / Z2  # nominal driven speed [rpm]


def scenario(short):
    if short:
        return dict(t_end=1.6, points=[(0.0, 0.0), (1.2, 2500.0)], step_time=1.35, step=0.25)
    return dict(t_end=3.2, points=[(0.0, 0.0), (1.2, 2500.0), (2.0, 10000.0)],
                step_time=2.6, step=0.25)


def setpoint(points, t):
    ts, ns = zip(*points)
    return float(np.interp(t, ts, ns))


def process_load(n_load_rpm, t, sc):
    """The driven machine's resisting torque at its speed n_load_rpm [N.m]: the square law
    through the nominal point, raised by the load step."""
    law = T_LOAD_NOM * (n_load_rpm / N_LOAD_NOM) ** 2
    return law * (1.0 + (sc["step"] if t >= sc["step_time"] else 0.0))


def moving(x, t, half):
    """Centered moving mean and max of x over [t-half_i, t+half_i] (half per sample)."""
    lo = np.searchsorted(t, t - half)
    hi = np.searchsorted(t, t + half, side="right")
    c = np.concatenate([[0.0], np.cumsum(x)])
    mean = (c[hi] - c[lo]) / np.maximum(hi - lo, 1)
    return mean, lo, hi


def orbit_amplitude(t, y, z, speed_rpm):
    """Gear-1 orbit radius about its moving centre, and its envelope. The window is one
    revolution at the local speed (between 20 ms and 0.2 s)."""
    half = np.clip(30.0 / np.maximum(np.abs(speed_rpm), 1.0), 0.01, 0.1)
    my, lo, hi = moving(y, t, half)
    mz, _, _ = moving(z, t, half)
    r = np.hypot(y - my, z - mz)
    env = np.array([r[a:b].max() for a, b in zip(lo, hi)])
    return r, env


# What each master records per communication point, and the FMU outputs it reads (names).
RECORD = ["t", "setpoint", "speed", "load_speed", "torque", "current", "voltage", "load",
          "gear1_y", "gear1_z", "output_torque", "stress"]
MOTOR_OUTPUTS = ["torque", "current", "voltage"]
ROTOR_OUTPUTS = ["drive.speed", "load.speed", "gear1.y", "gear1.z", "output_torque",
                 "stress.von_mises_max"]


def start_values(sc):
    """The two FMUs' start values for scenario sc, by name: (rotor integers, rotor reals,
    motor integers, motor reals)."""
    n0 = setpoint(sc["points"], 0.0)
    rotor_int = {"drive.mode": 1}
    rotor_real = {"drive.inertia": J_MOTOR, "load.inertia": J_LOAD, "input_speed": n0,
                  "input_torque": 0.0, "load_torque": process_load(n0 * Z1 / Z2, 0.0, sc)}
    motor_int = {"motor.speed_input": 1}
    motor_real = {"motor.J": J_MOTOR, "speed_start": n0, "speed_setpoint": n0,
                  "shaft_speed": n0}
    return rotor_int, rotor_real, motor_int, motor_real


def run_cosim(short=False, h=1e-4, rotor_path=None, motor_path=None, progress=True):
    """The scenario with communication step h [s]; the FMUs default to hgr.fmu's
    rotor_fmu() and motor_fmu(). Returns the recorded signals, the summary and the plots'
    orbit data."""
    sc = scenario(short)
    with Unpacked(rotor_path or rotor_fmu()) as ru, Unpacked(motor_path or motor_fmu()) as mu, \
            ru.instance("rotor") as rotor, mu.instance("motor") as motor:
        rec = _run(rotor, ru.vr, motor, mu.vr, sc, h, progress)
    rec["scenario"] = sc
    rec["short"] = short
    r, env = orbit_amplitude(rec["t"], rec["gear1_y"], rec["gear1_z"], rec["speed"])
    rec["orbit"], rec["orbit_env"] = r, env
    rec["summary"] = summarize(rec)
    return rec


def _run(rotor, rv, motor, mv, sc, h, progress):
    """The master loop of scenario sc over two instantiated FMUs (value references rv, mv
    by name); returns the recorded signals and the wall time [s]."""
    n_steps = int(round(sc["t_end"] / h))
    rec = {k: np.empty(n_steps + 1) for k in RECORD}
    wall = time.time()
    for s in (rotor, motor):
        s.setupExperiment(startTime=0.0, stopTime=sc["t_end"])
        s.enterInitializationMode()
    rotor_int, rotor_real, motor_int, motor_real = start_values(sc)
    for fmu, vr, ints, reals in [(rotor, rv, rotor_int, rotor_real),
                                 (motor, mv, motor_int, motor_real)]:
        fmu.setInteger([vr[n] for n in ints], list(ints.values()))
        fmu.setReal([vr[n] for n in reals], list(reals.values()))
    for s in (rotor, motor):
        s.exitInitializationMode()
    m_out = [mv[n] for n in MOTOR_OUTPUTS]
    r_out = [rv[n] for n in ROTOR_OUTPUTS]
    for k in range(n_steps + 1):
        t = k * h
        torque, current, voltage = motor.getReal(m_out)
        speed, load_speed, y, z, out_t, stress = rotor.getReal(r_out)
        sp = setpoint(sc["points"], t)
        load = process_load(load_speed, t, sc)
        for key, v in zip(RECORD, [t, sp, speed, load_speed, torque, current, voltage, load,
                                 y, z, out_t, stress]):
            rec[key][k] = v
        if k == n_steps:
            break
        rotor.setReal([rv["input_torque"], rv["load_torque"]], [torque, load])
        motor.setReal([mv["speed_setpoint"], mv["shaft_speed"]], [sp, speed])
        rotor.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        motor.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        if progress and k % 2000 == 0:
            print(f"  t = {t:.2f} s  n = {speed:7.1f} rpm  T = {torque:6.1f} N.m", flush=True)
    for s in (rotor, motor):
        s.terminate()
    rec["wall_s"] = time.time() - wall
    rec["rotor_warnings"] = rotor.warnings()
    return rec


def summarize(rec):
    t, n, sp, sc = rec["t"], rec["speed"], rec["setpoint"], rec["scenario"]
    target = sc["points"][-1][1]
    reached = np.nonzero(n >= 0.99 * target)[0]
    run_up = float(t[reached[0]]) if len(reached) else None
    # Peak of the orbit envelope below 3000 rpm during the run-up (before the hold).
    ramp_end = sc["points"][-1][0]
    sel = (t <= ramp_end) & (n > 300.0) & (n < 3000.0)
    i = np.nonzero(sel)[0][np.argmax(rec["orbit_env"][sel])]
    # At the hold the train is steady: the motor's mean torque carries the load reflected to
    # it, T_m = T_L z1/z2 (averaged over the last 0.2 s).
    end = t >= t[-1] - 0.2
    ratio = rec["load"][end].mean() * Z1 / Z2 / rec["torque"][end].mean()
    return dict(
        run_up_time_s=run_up,
        target_rpm=target,
        peak_orbit_m=float(rec["orbit_env"][i]),
        peak_orbit_speed_rpm=float(n[i]),
        peak_orbit_time_s=float(t[i]),
        orbit_at_2500rpm_m=float(rec["orbit_env"][np.nonzero(n >= 2400.0)[0][0]]),
        final_speed_rpm=float(n[-1]),
        final_setpoint_rpm=float(sp[-1]),
        final_speed_error=float(abs(n[-1] - sp[-1]) / sp[-1]),
        final_torque_Nm=float(rec["torque"][-1]),
        reflected_load_over_motor_torque=float(ratio),
        final_load_speed_rpm=float(rec["load_speed"][-1]),
        max_voltage_V=float(rec["voltage"].max()),
        max_stress_Pa=float(rec["stress"].max()),
        wall_s=float(rec["wall_s"]),
        rotor_warnings=rec["rotor_warnings"],
    )


def plot(rec, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out.mkdir(parents=True, exist_ok=True)
    t = rec["t"]
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, rec["setpoint"], "--", label="set-point")
    ax.plot(t, rec["speed"], label="drive.speed (motor)")
    ax.plot(t, rec["load_speed"] * Z2 / Z1, lw=0.8, label="load.speed z2/z1")
    for c in CRITICAL_RPM:
        ax.axhline(c, color="0.8", lw=0.8)
    ax.set(xlabel="t [s]", ylabel="speed [rpm]", title="Run-up: set-point vs actual")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "speed.png", dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, rec["torque"], label="motor shaft torque -> input_torque")
    ax.plot(t, rec["load"] * Z1 / Z2, label="load_torque z1/z2")
    ax.plot(t, rec["output_torque"] * Z1 / Z2, lw=0.6, label="output_torque z1/z2 (T_L + J_L a_L)")
    ax.set(xlabel="t [s]", ylabel="torque [N.m]", title="Torques on the motor shaft")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "torque.png", dpi=120)
    plt.close(fig)

    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 6))
    a1.plot(t, rec["orbit"] * 1e6, lw=0.4, color="0.6", label="orbit radius")
    a1.plot(t, rec["orbit_env"] * 1e6, label="envelope")
    a1.set(xlabel="t [s]", ylabel="gear 1 orbit [µm]")
    a1.legend()
    a2.plot(rec["speed"], rec["orbit_env"] * 1e6)
    for c in CRITICAL_RPM:
        a2.axvline(c, color="0.7", lw=0.8, ls="--")
    a2.set(xlabel="drive speed [rpm]", ylabel="envelope [µm]",
           title="gear 1 orbit amplitude vs speed (dashed: 1X critical speeds)")
    fig.tight_layout()
    fig.savefig(out / "orbit_amplitude.png", dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, rec["stress"] / 1e6)
    ax.set(xlabel="t [s]", ylabel="max von Mises stress [MPa]", title="Peak shaft stress")
    fig.tight_layout()
    fig.savefig(out / "stress.png", dpi=120)
    plt.close(fig)


def cli(run, default_out, description, argv=None):
    """The command line of a co-simulation script: its options, `run(short, h, rotor,
    motor)` (a run_cosim), summary.json and the plots into --out."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("--short", action="store_true", help="1.6 s run-up to 2500 rpm (CI)")
    ap.add_argument("--dt", type=float, default=1e-4, help="communication step [s]")
    ap.add_argument("--out", default=str(ROOT / default_out))
    ap.add_argument("--rotor", help="rotor FMU (default $HGR_FMU, else "
                    "target/fmu/HelicalGearRotor.fmu, built when missing)")
    ap.add_argument("--motor", help="motor FMU (default target/fmu/DcMotorPI.fmu, built "
                    "when missing)")
    ap.add_argument("--no-plots", action="store_true")
    a = ap.parse_args(argv)
    rec = run(a.short, a.dt, a.rotor, a.motor)
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "summary.json").write_text(json.dumps(rec["summary"], indent=2) + "\n")
    if not a.no_plots:
        plot(rec, out)
    print(json.dumps(rec["summary"], indent=2))
    print(f"wrote {out}/summary.json" + ("" if a.no_plots else " and 4 plots"))
    return 0


def main(argv=None):
    return cli(run_cosim, "out/cosim", __doc__.split("\n")[0], argv)


if __name__ == "__main__":
    sys.exit(main())
