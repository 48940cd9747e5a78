"""The FMI 3.0 FMUs in FMPy: HelicalGearRotor-fmi3.fmu and DcMotorPI-fmi3.fmu are the same
libraries as the 2.0 FMUs behind a second ABI, so on the same inputs they must give the
2.0 FMUs' outputs bit for bit (the 2.0 FMUs are the ones checked against the physics'
references elsewhere). Also the FMU state serialized through fmi3SerializeFMUState into a
fresh instance, and what an importer sees of a refusal. The XML and the schemas:
test_fmi3_xml.py."""

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi3 import FMU3Slave

from fmu_scripts.hgr.fmu import motor_fmu, motor_fmu3, rotor_fmu, rotor_fmu3

STOP, STEP = 0.05, 1e-3
TORQUE, RIPPLE, RIPPLE_HZ = 126.0, 12.6, 32.0


def outputs(path):
    md = read_model_description(str(path))
    return [v.name for v in md.modelVariables if v.causality == "output"]


def ripple_input():
    """input_torque = 126 + 12.6 sin(2π·32 t) N·m, sampled finer than the step (FMPy applies
    the interpolated value at each communication point, to both FMUs alike); the other
    inputs at their start values."""
    md = read_model_description(str(rotor_fmu()))
    inputs = [v for v in md.modelVariables if v.causality == "input"]
    t = np.linspace(0.0, STOP, 501)
    signal = np.zeros(t.size, dtype=[("time", np.float64)] + [(v.name, np.float64) for v in inputs])
    signal["time"] = t
    for v in inputs:
        signal[v.name] = float(v.start)
    signal["input_torque"] = TORQUE + RIPPLE * np.sin(2 * np.pi * RIPPLE_HZ * t)
    return signal


def run(path, **kwargs):
    return simulate_fmu(str(path), stop_time=STOP, step_size=STEP, output_interval=STEP,
                        output=outputs(path), **kwargs)


def test_the_rotor_gives_the_fmi2_outputs_bit_for_bit():
    """0.05 s of the paper's case with the 32 Hz ripple on input_torque, step 1 ms."""
    r2 = run(rotor_fmu(), input=ripple_input())
    r3 = run(rotor_fmu3(), input=ripple_input())
    assert len(r2) == len(r3) == round(STOP / STEP) + 1
    assert np.array_equal(r2["time"], r3["time"])
    names = outputs(rotor_fmu())
    assert names == outputs(rotor_fmu3()) and len(set(names)) == len(names) > 0
    for name in names:
        assert np.array_equal(r2[name], r3[name]), name
    # the run is not trivial: the rotor responds to the ripple
    assert np.ptp(r3["mesh.force"]) > 1000.0


def test_the_motor_gives_the_fmi2_outputs_bit_for_bit():
    r2 = run(motor_fmu(), start_values={"speed_setpoint": 3000.0})
    r3 = run(motor_fmu3(), start_values={"speed_setpoint": 3000.0})
    for name in outputs(motor_fmu()):
        assert np.array_equal(r2[name], r3[name]), name


class Log:
    def __init__(self):
        self.lines = []

    def __call__(self, env, status, category, message):
        self.lines.append((int(status), category.decode(), message.decode()))


@pytest.fixture
def unpacked3():
    return extract(str(rotor_fmu3()))


def instance(unpacked, name, log):
    md = read_model_description(unpacked)
    fmu = FMU3Slave(guid=md.instantiationToken, unzipDirectory=unpacked,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    fmu.instantiate(logMessage=log)
    return md, fmu


def test_a_serialized_state_continues_bit_for_bit_in_a_fresh_instance(unpacked3):
    md, a = instance(unpacked3, "a", Log())
    vr = {v.name: v.valueReference for v in md.modelVariables}
    outs = [vr[n] for n in ("mesh.force", "gear1.y", "drive.speed", "stress.von_mises_max")]
    a.enterInitializationMode(startTime=0.0)
    a.exitInitializationMode()
    t = 0.0
    for _ in range(10):
        a.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
        t += STEP
    state = a.getFMUState()
    blob = a.serializeFMUState(state)
    a.freeFMUState(state)
    _, b = instance(unpacked3, "b", Log())
    restored = b.deserializeFMUState(blob)
    b.setFMUState(restored)
    b.freeFMUState(restored)
    for _ in range(10):
        a.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
        b.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
        t += STEP
        assert a.getFloat64(outs) == b.getFloat64(outs)
        assert b.getFloat64([vr["time"]]) == [pytest.approx(t, abs=1e-12)]
    for f in (a, b):
        f.terminate()
        f.freeInstance()


def test_an_importer_sees_a_status_and_a_message_and_a_terminated_instance(unpacked3):
    log = Log()
    md, fmu = instance(unpacked3, "bad", log)
    fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    with pytest.raises(Exception, match="status 3"):  # fmi3Error
        fmu.doStep(currentCommunicationPoint=1.0, communicationStepSize=STEP)
    assert any(s == 3 and "currentCommunicationPoint" in m for s, _, m in log.lines), log.lines
    # FMI 3.0 §2.3.1: after fmi3Error the instance is Terminated; DoStep is refused ...
    with pytest.raises(Exception):
        fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=STEP)
    assert "illegal call sequence" in log.lines[-1][2]
    # ... values stay readable, and fmi3Reset makes it usable again
    assert fmu.getFloat64([0]) == [0.0]
    fmu.reset()
    fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=STEP)
    fmu.terminate()
    fmu.freeInstance()


def test_omsimulator_runs_both_rotor_fmus_as_fmpy_does(tmp_path):
    """Each rotor FMU (2.0 and 3.0) as a single-FMU model in OMSimulator's 3.x Python API
    where it is installed (docs/fmu.md, "Building OMSimulator"): 0.01 s at 1 ms with
    input_torque = 10 N·m give FMPy's simulate_fmu outputs bit for bit. Not the paper's
    126 N·m: its fmi2Warning/fmi3Warning from ExitInitializationMode (the validity
    warnings) is a failure to OMSimulator, which then does not initialize."""
    oms = pytest.importorskip(
        "OMSimulator", reason="OMSimulator is not importable: build it from source (docs/"
        "fmu.md, Building OMSimulator) and put the install's lib/x86_64-linux-gnu on "
        "PYTHONPATH")
    stop, step, names = 0.01, 1e-3, ["mesh.force", "mesh.dte", "gear1.y"]
    entry = "/".join(("resources", "rotor.fmu"))  # inside OMSimulator's SSP, not this repository
    for path in (rotor_fmu(), rotor_fmu3()):
        ssp = oms.SSP(temp_dir=str(tmp_path))
        ssp.addResource(str(path), new_name=entry)
        ssp.addComponent(oms.CRef("default", "rotor"), entry)
        ssp.setValue(oms.CRef("default", "rotor", "input_torque"), 10.0)
        model = ssp.instantiate()
        try:
            model.setResultFile("")  # else it writes model_res.mat into the working directory
            model.setStopTime(stop)
            model.setFixedStepSize(step)
            model.initialize()
            model.simulate()
            got = [model.getValue(oms.CRef("default", "rotor", n)) for n in names]
            model.terminate()
        finally:
            model.delete()  # the API names every model "model": free it for the next
        ref = simulate_fmu(str(path), stop_time=stop, step_size=step, output_interval=step,
                           start_values={"input_torque": 10.0}, output=names)[-1]
        assert ref["time"] == pytest.approx(stop, abs=1e-12)
        assert got == [float(ref[n]) for n in names], path
        assert abs(got[0]) > 1000.0  # the mesh is loaded: not a run at rest
