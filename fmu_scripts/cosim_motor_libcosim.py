"""The two-way motor-rotor co-simulation of fmu_scripts/cosim_motor.py with libcosim as the
master (libcosimpy, the Open Simulation Platform's C++ co-simulation library).

Run:  .venv/bin/python -m fmu_scripts.cosim_motor_libcosim [--short] [--out out/cosim_libcosim]
from the repository root (builds the two FMUs when missing, like cosim_motor.py).

The same system and scenario: libcosim instantiates both FMUs, holds the two connections
and steps them with its fixed-step algorithm (outputs of step k are the inputs of step
k + 1, the Jacobi exchange of cosim_motor.py):
  motor.torque       -> rotor.input_torque    (a libcosim connection)
  rotor.drive.speed  -> motor.shaft_speed     (a libcosim connection)
The two signals that are not FMU outputs come from this script between steps, through
libcosim's override manipulator: the speed set-point of the scenario, and the driven
machine's load law T_L(rotor.load.speed) read through a last-value observer.
"""

import sys
import time

import numpy as np

from fmu_scripts import cosim_motor
from fmu_scripts.cosim_motor import Z1, Z2, process_load, scenario, setpoint
from fmu_scripts.hgr.fmu import motor_fmu, rotor_fmu

NS = 1_000_000_000  # libcosim's time unit: nanoseconds per second


def _references(execution, index):
    """Name -> value reference of one slave's variables."""
    return {v.name.decode(): v.reference for v in execution.slave_variables(index)}


def run_cosim(short=False, h=1e-4, rotor_path=None, motor_path=None, progress=True):
    """cosim_motor.run_cosim's scenario with libcosim as the master; the same record."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    sc = scenario(short)
    step_ns = round(h * NS)
    if abs(step_ns / NS - h) > 1e-15:
        raise ValueError(f"h = {h} s is not a whole number of nanoseconds")
    execution = CosimExecution.from_step_size(step_ns)
    rotor = execution.add_local_slave(
        CosimLocalSlave(fmu_path=str(rotor_path or rotor_fmu()), instance_name="rotor"))
    motor = execution.add_local_slave(
        CosimLocalSlave(fmu_path=str(motor_path or motor_fmu()), instance_name="motor"))
    rv, mv = _references(execution, rotor), _references(execution, motor)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    override = CosimManipulator.create_override()
    execution.add_manipulator(override)

    rotor_int, rotor_real, motor_int, motor_real = cosim_motor.start_values(sc)
    for index, vr, ints, reals in [(rotor, rv, rotor_int, rotor_real),
                                   (motor, mv, motor_int, motor_real)]:
        for name, value in ints.items():
            execution.integer_initial_value(index, vr[name], value)
        for name, value in reals.items():
            execution.real_initial_value(index, vr[name], value)
    execution.connect_real_variables(motor, mv["torque"], rotor, rv["input_torque"])
    execution.connect_real_variables(rotor, rv["drive.speed"], motor, mv["shaft_speed"])

    n_steps = int(round(sc["t_end"] / h))
    rec = {k: np.empty(n_steps) for k in cosim_motor.RECORD}
    m_out = [mv[n] for n in cosim_motor.MOTOR_OUTPUTS]
    r_out = [rv[n] for n in cosim_motor.ROTOR_OUTPUTS]
    wall = time.time()
    load_speed = rotor_real["input_speed"] * Z1 / Z2
    # The record starts after the first step: libcosim initializes the FMUs in it.
    for k in range(n_steps):
        t = k * h
        load = process_load(load_speed, t, sc)
        override.slave_real_values(rotor, [rv["load_torque"]], [load])
        override.slave_real_values(motor, [mv["speed_setpoint"]], [setpoint(sc["points"], t)])
        if not execution.step():
            raise RuntimeError(f"libcosim step failed at t = {t} s")
        t = (k + 1) * h
        torque, current, voltage = observer.last_real_values(motor, m_out)
        speed, load_speed, y, z, out_t, stress = observer.last_real_values(rotor, r_out)
        values = [t, setpoint(sc["points"], t), speed, load_speed, torque, current, voltage,
                  process_load(load_speed, t, sc), y, z, out_t, stress]
        for key, v in zip(cosim_motor.RECORD, values):
            rec[key][k] = v
        if progress and k % 2000 == 0:
            print(f"  t = {t:.2f} s  n = {speed:7.1f} rpm  T = {torque:6.1f} N.m", flush=True)
    rec["wall_s"] = time.time() - wall
    rec["rotor_warnings"] = None  # libcosim logs the FMUs' messages itself
    rec["scenario"] = sc
    rec["short"] = short
    rec["orbit"], rec["orbit_env"] = cosim_motor.orbit_amplitude(
        rec["t"], rec["gear1_y"], rec["gear1_z"], rec["speed"])
    rec["summary"] = cosim_motor.summarize(rec)
    return rec


def main(argv=None):
    return cosim_motor.cli(run_cosim, "out/cosim_libcosim", __doc__.split("\n")[0], argv)


if __name__ == "__main__":
    sys.exit(main())
