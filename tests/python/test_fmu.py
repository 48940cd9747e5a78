"""The packaged FMU as an FMI master sees it, through FMPy.

Run: bash fmu_scripts/test_python.sh (venv, FMU build, pytest), or
     .venv/bin/python -m pytest tests/python (from the repository root)
(conftest.py builds the FMU when it is missing; HGR_FMU=path selects another one).
The first tests check FMI behaviour, the later ones the paper case's physics.
"""

import math
import pathlib

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

# The paper case: 126 N.m at 10,000 rpm, z1 = 17, z2 = 60.
TORQUE, SPEED, Z1, Z2 = 126.0, 10000.0, 17, 60


def outputs(md):
    return [v.valueReference for v in md.modelVariables if v.causality == "output"]


def slave(unpacked, name, reals=None, integers=None, strings=None, initialize=True):
    """An instance with parameters set before initialization."""
    v = unpacked.vr
    s = unpacked.instance(name)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for setter, values in ((s.setReal, reals), (s.setInteger, integers), (s.setString, strings)):
        if values:
            setter([v[k] for k in values], list(values.values()))
    if initialize:
        s.exitInitializationMode()
    return s


def test_validate_reports_no_problems(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_model_description_capabilities(unpacked):
    md = unpacked.md
    cs = md.coSimulation
    assert md.modelName == "HelicalGearRotor"
    assert cs.modelIdentifier == "HelicalGearRotor"
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canInterpolateInputs
    assert cs.maxOutputDerivativeOrder == 1
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert cs.canNotUseMemoryManagementFunctions
    assert md.modelExchange is None
    names = unpacked.vr
    for n in ["input_torque", "input_speed", "gear1.theta_z", "bearing4.Fz", "stress.safety_factor",
              "output_torque", "modal.f10", "solver.dt", "model.config"]:
        assert n in names
    assert (pathlib.Path(unpacked.dir) / "resources/paper_case.json").is_file()
    assert (pathlib.Path(unpacked.dir) / "documentation/index.html").is_file()


def ripple(t):
    """The paper's torsional excitation: a 32 Hz ripple of 10 % on the drive torque."""
    return TORQUE + 12.6 * np.sin(2 * np.pi * 32.0 * t)


def test_simulate_with_32hz_torque_ripple(fmu_path):
    stop = 0.05
    t = np.linspace(0.0, stop, 501)
    signal = np.array(list(zip(t, ripple(t))), dtype=[("time", np.float64), ("input_torque", np.float64)])
    result = simulate_fmu(
        fmu_path,
        fmi_type="CoSimulation",
        stop_time=stop,
        output_interval=1e-4,
        input=signal,
        output=["gear1.y", "gear2.theta_x", "mesh.stiffness", "mesh.force", "mesh.dte",
                "stress.unified_max", "stress.safety_factor", "output_torque", "bearing1.Fy"],
    )
    assert len(result) == 501
    for name in result.dtype.names:
        assert np.all(np.isfinite(result[name])), name
    assert np.ptp(result["mesh.force"]) > 0, "the outputs respond to the input"
    # The load coupling carries T z2/z1 on average (static start, 10 % ripple around it).
    mean_out = np.mean(result["output_torque"])
    assert abs(mean_out - TORQUE * Z2 / Z1) < 0.1 * TORQUE * Z2 / Z1, mean_out
    # The time-varying mesh stiffness moves between its extremes, the safety factor is finite.
    assert np.ptp(result["mesh.stiffness"]) > 0.05 * np.mean(result["mesh.stiffness"])
    assert np.all(result["stress.safety_factor"] > 1.0)


def test_simulate_with_start_values(fmu_path):
    stop = 0.01
    t = np.linspace(0.0, stop, 101)
    signal = np.array(list(zip(t, ripple(t))), dtype=[("time", np.float64), ("input_torque", np.float64)])
    result = simulate_fmu(
        fmu_path,
        fmi_type="CoSimulation",
        stop_time=stop,
        output_interval=1e-4,
        input=signal,
        start_values={"input_speed": 6000.0, "shaft.elements": 10, "mesh.model": 0},
        output=["gear1.y", "mesh.stiffness", "mesh.frequency"],
    )
    assert np.all(np.isfinite(result["gear1.y"]))
    assert np.allclose(result["mesh.frequency"], Z1 * 6000.0 / 60.0)
    assert np.ptp(result["mesh.stiffness"]) == 0.0, "mesh.model 0: constant mean stiffness"


def test_input_derivatives_ramp_the_input_within_a_step(unpacked):
    # (FMPy 0.3.32's simulate_fmu(set_input_derivatives=True) assumes 9 inputs, so the
    # derivatives are set by hand here.)
    v = unpacked.vr
    outs = outputs(unpacked.md)
    ramped, held = slave(unpacked, "ramped"), slave(unpacked, "held")
    t, h = 0.0, 1e-4
    for _ in range(5):
        ramped.setRealInputDerivatives([v["input_torque"]], [1], [2.0e4])
        ramped.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        held.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
    a, b = ramped.getReal(outs), held.getReal(outs)
    assert all(math.isfinite(x) for x in a) and a != b
    # the slope is cleared after each step: both continue from their own states
    ramped.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    for x in (ramped, held):
        x.terminate()
        x.freeInstance()


def test_calculated_parameters(unpacked):
    v = unpacked.vr
    s = slave(unpacked, "calc")
    fm, eps_a, eps_b, k_mean = s.getReal([v["mesh.frequency"], v["mesh.contact_ratio"],
                                          v["mesh.overlap_ratio"], v["mesh.stiffness_mean"]])
    assert math.isclose(fm, Z1 * SPEED / 60.0, rel_tol=1e-12)
    assert abs(eps_a - 1.515) < 5e-3 and abs(eps_b - 1.089) < 5e-3
    assert 1e8 < k_mean < 1e10
    modal = s.getReal([v[f"modal.f{i}"] for i in range(1, 11)])
    assert modal[0] > 0 and all(a <= b for a, b in zip(modal, modal[1:]))
    # The damped modes' ratios: the first (torsional, 6.4 Hz) sits at the lower end of the
    # automatic Rayleigh band, 2 % (docs/model.md#damped-modes); all are light.
    zeta = s.getReal([v[f"modal.zeta{i}"] for i in range(1, 11)])
    assert abs(zeta[0] - 0.02) < 1e-3 and all(0.0 < z < 0.05 for z in zeta), zeta
    s.terminate()
    s.freeInstance()


def test_backlash_parts_the_teeth_at_a_light_load(fmu_path):
    # 5 N.m at 3,000 rpm with 20 um of backlash: the eccentric masses make the teeth rattle
    # once a revolution (docs/model.md#backlash-and-contact-loss).
    result = simulate_fmu(
        fmu_path,
        fmi_type="CoSimulation",
        stop_time=0.1,
        output_interval=2.5e-4,
        start_values={"input_torque": 5.0, "input_speed": 3000.0, "mesh.backlash": 20e-6},
        output=["mesh.contact", "mesh.force"],
    )
    contact, force = result["mesh.contact"], result["mesh.force"]
    assert np.all((contact >= -1.0) & (contact <= 1.0))
    assert np.min(contact) < 0.0, "back-flank contact"
    assert np.any((contact > 0.0) & (contact < 1.0)), "steps partly apart"
    # A step spent apart ends apart: no tooth force.
    apart = contact == 0.0
    assert np.any(apart) and np.all(force[apart] == 0.0)


def run(s, unpacked, t0, steps):
    """Variable step sizes; returns outputs after each step."""
    v = unpacked.vr
    outs = outputs(unpacked.md)
    rows, t = [], t0
    for h in steps:
        s.setReal([v["input_torque"]], [126.0 + 30.0 * np.sin(300.0 * t)])
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        rows.append(s.getReal(outs))
    return rows, t


STEPS = [1e-4, 5e-5, 2e-4, 1.5e-4, 1e-4, 3e-5, 7e-5, 1e-4]


def test_variable_step_sizes_land_on_the_communication_points(unpacked):
    s = slave(unpacked, "var")
    rows, t = run(s, unpacked, 0.0, STEPS)
    assert all(all(math.isfinite(x) for x in r) for r in rows)
    status = s.getRealStatus(2)  # fmi2LastSuccessfulTime
    assert math.isclose(status, t, rel_tol=0, abs_tol=1e-15)
    s.terminate()
    s.freeInstance()


def test_state_set_and_serialize_continue_bit_identically(unpacked):
    s = slave(unpacked, "a")
    _, t = run(s, unpacked, 0.0, STEPS)
    state = s.getFMUstate()
    blob = s.serializeFMUstate(state)
    reference, _ = run(s, unpacked, t, STEPS)

    s.setFMUstate(state)
    again, _ = run(s, unpacked, t, STEPS)
    assert again == reference  # bit-identical floats

    restored = s.deSerializeFMUstate(blob)
    s.setFMUstate(restored)
    from_bytes, _ = run(s, unpacked, t, STEPS)
    assert from_bytes == reference
    s.freeFMUstate(state)
    s.freeFMUstate(restored)

    # a fresh instance continues from the serialized bytes as well
    b = slave(unpacked, "b")
    st = b.deSerializeFMUstate(blob)
    b.setFMUstate(st)
    other, _ = run(b, unpacked, t, STEPS)
    assert other == reference
    b.freeFMUstate(st)
    for x in (s, b):
        x.terminate()
        x.freeInstance()


def test_two_instances_with_different_parameters_are_independent(unpacked):
    md, v = unpacked.md, unpacked.vr
    a = slave(unpacked, "a", reals={"shaft.radius": 0.02, "input_speed": 8000.0})
    b = slave(unpacked, "b")
    t = 0.0
    for _ in range(10):
        a.doStep(currentCommunicationPoint=t, communicationStepSize=1e-4)
        b.doStep(currentCommunicationPoint=t, communicationStepSize=1e-4)
        t += 1e-4
    solo = slave(unpacked, "solo")
    t = 0.0
    for _ in range(10):
        solo.doStep(currentCommunicationPoint=t, communicationStepSize=1e-4)
        t += 1e-4
    assert b.getReal(outputs(md)) == solo.getReal(outputs(md))
    assert a.getReal(outputs(md)) != b.getReal(outputs(md))
    assert a.getReal([v["modal.f1"]]) != b.getReal([v["modal.f1"]])
    for x in (a, b, solo):
        x.terminate()
        x.freeInstance()


def test_model_config_paper_case_from_the_resources_equals_the_parameters(unpacked):
    a = slave(unpacked, "params")
    b = slave(unpacked, "config", strings={"model.config": "paper_case.json"})
    ra, _ = run(a, unpacked, 0.0, STEPS)
    rb, _ = run(b, unpacked, 0.0, STEPS)
    assert ra == rb
    for x in (a, b):
        x.terminate()
        x.freeInstance()


def test_bad_parameter_is_an_error_at_initialization_and_recoverable(unpacked):
    v = unpacked.vr
    s = slave(unpacked, "bad", reals={"shaft.radius": -0.01}, initialize=False)
    with pytest.raises(Exception):
        s.exitInitializationMode()
    s.setReal([v["shaft.radius"]], [0.015])
    s.exitInitializationMode()
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-4)
    s.terminate()
    s.freeInstance()


def test_illegal_call_is_an_error(unpacked):
    s = unpacked.instance("x")
    with pytest.raises(Exception):
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-4)
    s.freeInstance()


def test_modal_reduction_follows_the_full_model_and_round_trips(unpacked):
    """solver.reduction = 40 against the full model over 0.03 s of the paper case, its
    state through serialize/deserialize, and 128 elements per shaft (the cap: 130 is
    refused)."""
    v = unpacked.vr
    names = ["gear1.y", "gear1.z", "mesh.force", "stress.von_mises_max"]
    refs = [v[n] for n in names]
    full = slave(unpacked, "full")
    red = slave(unpacked, "red", integers={"solver.reduction": 40})
    a, b = [], []
    for k in range(300):
        for s, rows in ((full, a), (red, b)):
            s.doStep(currentCommunicationPoint=k * 1e-4, communicationStepSize=1e-4)
            rows.append(s.getReal(refs))
    a, b = np.array(a), np.array(b)
    dev = np.max(np.abs(a - b), axis=0) / np.max(np.abs(a), axis=0)
    assert np.all(dev < 1e-2), dict(zip(names, dev))

    state = red.getFMUstate()
    blob = red.serializeFMUstate(state)
    reference, t = run(red, unpacked, 0.03, STEPS)
    fresh = slave(unpacked, "fresh", integers={"solver.reduction": 40})
    st = fresh.deSerializeFMUstate(blob)
    fresh.setFMUstate(st)
    again, _ = run(fresh, unpacked, 0.03, STEPS)
    assert again == reference  # bit-identical floats
    fresh.freeFMUstate(st)
    red.freeFMUstate(state)

    big = slave(unpacked, "big", integers={"solver.reduction": 40, "shaft.elements": 128})
    for k in range(20):
        big.doStep(currentCommunicationPoint=k * 1e-4, communicationStepSize=1e-4)
    y = big.getReal(refs)
    assert all(math.isfinite(x) for x in y)
    assert abs(y[0] - a[19, 0]) < 1e-2 * np.max(np.abs(a[:, 0]))  # converged discretization
    refused = slave(unpacked, "refused", integers={"solver.reduction": 40, "shaft.elements": 130},
                    initialize=False)
    with pytest.raises(Exception):
        refused.exitInitializationMode()
    for s in (full, red, fresh, big):
        s.terminate()
        s.freeInstance()
    refused.freeInstance()
