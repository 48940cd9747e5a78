"""The DC motor FMU alone and the two-way motor-rotor co-simulation (fmu_scripts/cosim_motor.py).

Run: bash fmu_scripts/test_python.sh (builds both FMUs), or from the repository root
     .venv/bin/python -m pytest tests/python/test_cosim.py (conftest.py builds them if missing)
"""

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from fmu_scripts import cosim_motor

FORWARD_CRITICAL_RPM = 1750.0  # first forward lateral 1X critical (out/critical_speeds.csv)


def test_motor_fmu_validates(motor_path):
    assert validate_fmu(motor_path) == []


def test_motor_fmu_reaches_its_setpoint_under_load(motor_path):
    r = simulate_fmu(motor_path, stop_time=1.0, output_interval=1e-3,
                     start_values={"speed_setpoint": 3000.0, "load_torque": 50.0},
                     output=["speed", "torque", "current", "voltage"])
    assert abs(r["speed"][-1] - 3000.0) < 3.0
    # steady state: k_t i = T_load + b omega
    assert abs(r["torque"][-1] - (50.0 + 1e-3 * 3000.0 * np.pi / 30.0)) < 0.5
    assert np.all(np.abs(r["voltage"]) <= 600.0)


@pytest.fixture(scope="module")
def short_run(fmu_path, motor_path):
    return cosim_motor.run_cosim(short=True, rotor_path=fmu_path, motor_path=motor_path,
                                 progress=False)


def test_run_up_peaks_at_the_first_forward_critical_speed(short_run):
    s = short_run["summary"]
    # a run-up peak lags the critical speed (here 2080 rpm/s through it)
    assert 0.9 * FORWARD_CRITICAL_RPM < s["peak_orbit_speed_rpm"] < 1.3 * FORWARD_CRITICAL_RPM, s
    assert s["peak_orbit_m"] > 1.5 * s["orbit_at_2500rpm_m"], s
    n, env = short_run["speed"], short_run["orbit_env"]
    below = (n > 500.0) & (n < 1000.0)
    assert env[below].max() < 0.5 * s["peak_orbit_m"], s


def test_motor_tracks_its_setpoint_after_the_run_up(short_run):
    s = short_run["summary"]
    assert s["final_speed_error"] < 0.01, s
    assert s["run_up_time_s"] < 1.3, s
    t, n, sp = short_run["t"], short_run["speed"], short_run["setpoint"]
    ramp = (t > 0.2) & (t < 1.2)
    # PI with K_v = 40 1/s: ramp lag 2083 rpm/s / 40 = 52 rpm
    assert np.max(np.abs(n[ramp] - sp[ramp])) < 100.0
    assert np.all(np.isfinite(short_run["gear1_y"]))
    assert s["max_voltage_V"] <= 600.0


def test_the_motor_feels_the_train_inertia(short_run):
    """Two-way: on the first ramp the motor's shaft torque minus the reflected load equals
    J_total dw/dt, J_total by hand: the motor's rotor, the train of the paper's case
    (0.13943 kg.m2: shafts, gears, eccentric masses; tests/physics/drive_modes.rs) and the driven
    machine reflected, J_L (z1/z2)^2; dw/dt fitted to drive.speed."""
    t, n = short_run["t"], short_run["speed"]
    ramp = (t > 0.3) & (t < 1.1)
    accel = np.polyfit(t[ramp], n[ramp] * np.pi / 30.0, 1)[0]
    ratio = cosim_motor.Z1 / cosim_motor.Z2
    j_total = cosim_motor.J_MOTOR + 0.139433 + cosim_motor.J_LOAD * ratio ** 2
    net = (short_run["torque"][ramp] - short_run["load"][ramp] * ratio).mean()
    # measured 1.3 % (the PI loop's torque ripple over the window)
    assert abs(net / (j_total * accel) - 1.0) < 0.03, (net, j_total * accel)
    # the load turns at z1/z2 of the drive (torsional vibration aside)
    speeds = short_run["load_speed"][ramp] / n[ramp]
    assert abs(speeds.mean() / ratio - 1.0) < 2e-3


def test_an_unloaded_start_has_no_validity_warning(short_run):
    # the train starts at rest without torque: its static state is the undeformed one
    assert short_run["summary"]["rotor_warnings"] == [], short_run["summary"]


def test_libcosim_runs_the_same_system(short_run, fmu_path, motor_path):
    """The same two-way system with libcosim as the master (its connections, fixed-step
    algorithm, override manipulator and observer: fmu_scripts/cosim_motor_libcosim.py). A
    check of the FMUs in a second master, not of the physics: both masters exchange the same
    values at the same points, so the records agree to round-off (measured 1.4e-13 of each
    signal's range; libcosim counts time in nanoseconds)."""
    from fmu_scripts import cosim_motor_libcosim
    lc = cosim_motor_libcosim.run_cosim(short=True, rotor_path=fmu_path, motor_path=motor_path,
                                        progress=False)
    assert np.array_equal(lc["t"], short_run["t"][1:])
    for key in ["speed", "load_speed", "torque", "current", "gear1_y", "gear1_z",
                "output_torque", "stress"]:
        ref, got = short_run[key][1:], lc[key]
        assert np.max(np.abs(got - ref)) < 1e-9 * np.max(np.abs(ref)), key
