"""The motor and the gearbox as one SSP 1.0 system (fmu_scripts/ssp.py, written to
target/ssp/MotorGearbox.ssp by fmu_scripts/build_ssp.sh): the archive, its XML against the
SSP 1.0 schemas that FMPy ships, and the system run by FMPy, by libcosim and by OMSimulator
(that test skips where OMSimulator is not importable).

Run: bash fmu_scripts/test_python.sh, or from the repository root
     .venv/bin/python -m pytest -q tests/python/test_ssp.py
(with OMSimulator: PYTHONPATH=<its install>/lib/x86_64-linux-gnu, docs/fmu.md "Building
OMSimulator").

The masters run the same 0.1 s from rest, set-point 2500 rpm, h = 1e-4 s. They agree to
round-off only because the comparison is made the same on every side:
* FMPy's simulate_ssp applies no ssd:ParameterBinding: the test hands it the SSD's bindings
  as its parameter_set (names "instance.variable"), as libcosim and OMSimulator apply them;
* FMPy feeds every connected input 0.0 on the first step, libcosim the FMUs' initial
  outputs: from rest both are 0 (no current, no speed);
* FMPy ignores the DefaultExperiment and its OSP step annotation, and OMSimulator's Python
  API takes the stop time from it: the test passes the stop time and the step to both;
* FMPy's row k is stamped with the step's start time and holds the values at its end;
* the SSD lists only the connected inputs: FMPy's simulate_ssp wires an unconnected input
  connector to the source of the connection matched before it (with every input listed,
  rotor.drive.speed would drive dcmotor.speed_setpoint and dcmotor.torque
  rotor.load_torque).
"""

import multiprocessing
import os
import pathlib
import zipfile
import xml.etree.ElementTree as ET
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest
from fmpy import read_model_description

from fmu_scripts import ssp

NS = ssp.NS
T_RUN = 0.1  # [s]
RES = "resources"  # the archive's folder, not the repository's
ROTOR, MOTOR = ssp.ROTOR, ssp.MOTOR  # the instance names, "rotor" and "dcmotor"
FILES = {"SystemStructure.ssd", f"{RES}/rotor.ssv", f"{RES}/dcmotor.ssv",
         f"{RES}/HelicalGearRotor.fmu", f"{RES}/DcMotorPI.fmu"}
SHARED = [(ROTOR, "drive.speed"), (MOTOR, "torque"), (MOTOR, "current")]


@pytest.fixture(scope="module")
def archive(tmp_path_factory, fmu_path, motor_path):
    """A fresh build of the SSP from the session's FMUs."""
    return ssp.build(tmp_path_factory.mktemp("ssp") / "MotorGearbox.ssp", rotor=fmu_path,
                     motor=motor_path)


@pytest.fixture(scope="module")
def ssd(archive):
    with zipfile.ZipFile(archive) as z:
        return ET.fromstring(z.read("SystemStructure.ssd"))


@pytest.fixture(scope="module")
def ssvs(archive):
    """The parameter sets by instance name."""
    with zipfile.ZipFile(archive) as z:
        return {inst: ET.fromstring(z.read(path)) for inst, path in ssp.PARAMETER_SETS.items()}


@pytest.fixture(scope="module")
def models(fmu_path, motor_path):
    """FMPy's reading of the two model descriptions (not ssp.py's), by instance name."""
    return {ROTOR: read_model_description(fmu_path), MOTOR: read_model_description(motor_path)}


def components(ssd):
    return {c.get("name"): c for c in ssd.iterfind("ssd:System/ssd:Elements/ssd:Component", NS)}


def test_the_archive_holds_the_system_and_the_fmus(archive, fmu_path, motor_path):
    with zipfile.ZipFile(archive) as z:
        assert set(z.namelist()) == FILES
        assert z.read(f"{RES}/HelicalGearRotor.fmu") == pathlib.Path(fmu_path).read_bytes()
        assert z.read(f"{RES}/DcMotorPI.fmu") == pathlib.Path(motor_path).read_bytes()


def test_the_built_archive_is_the_fresh_one(archive):
    """target/ssp/MotorGearbox.ssp (build_ssp.sh, run by test_python.sh) is up to date: the
    build is reproducible byte for byte."""
    if os.environ.get("HGR_FMU") or not ssp.SSP.exists():
        pytest.skip("no target/ssp/MotorGearbox.ssp of the target/fmu FMUs")
    assert ssp.SSP.read_bytes() == archive.read_bytes()


def test_the_xml_validates_against_the_ssp_1_0_schemas(ssd, ssvs):
    from lxml import etree
    import fmpy.ssp
    schemas = pathlib.Path(fmpy.ssp.__file__).parent / "schema"
    files = [(ssd, "SystemStructureDescription.xsd")]
    files += [(ssv, "SystemStructureParameterValues.xsd") for ssv in ssvs.values()]
    for root, xsd in files:
        schema = etree.XMLSchema(file=str(schemas / xsd))
        doc = etree.fromstring(ET.tostring(root))
        assert schema.validate(doc), schema.error_log
        assert root.get("version") == "1.0"
    assert ssd.tag == f"{{{NS['ssd']}}}SystemStructureDescription"
    assert all(ssv.tag == f"{{{NS['ssv']}}}ParameterSet" for ssv in ssvs.values())


def test_the_components_carry_the_fmus_variables(ssd, models):
    """Every output and (calculated) parameter of each FMU is a connector of its kind, type
    and unit; of the inputs, the connected ones."""
    comps = components(ssd)
    assert {n: c.get("source") for n, c in comps.items()} == ssp.SOURCES
    connected = {ROTOR: {"input_torque"}, MOTOR: {"shaft_speed"}}
    for name, md in models.items():
        want = {v.name: (v.causality, v.type, v.unit) for v in md.modelVariables
                if v.causality in ("output", "parameter", "calculatedParameter")
                or v.name in connected[name]}
        got = {}
        for c in comps[name].iterfind("ssd:Connectors/ssd:Connector", NS):
            (t,) = list(c)
            got[c.get("name")] = (c.get("kind"), t.tag.split("}")[1], t.get("unit"))
        assert got == want, name


def test_the_connections_are_the_two_way_coupling(ssd, models):
    """cosim_motor.py's exchange: the motor's shaft torque drives the train, the train's
    drive speed is the motor's; each an output to an input of the same unit."""
    conns = [tuple(c.get(k) for k in ("startElement", "startConnector", "endElement",
                                      "endConnector"))
             for c in ssd.iterfind("ssd:System/ssd:Connections/ssd:Connection", NS)]
    assert conns == [(MOTOR, "torque", ROTOR, "input_torque"),
                     (ROTOR, "drive.speed", MOTOR, "shaft_speed")]
    var = {i: {v.name: v for v in md.modelVariables} for i, md in models.items()}
    for a, ac, b, bc in conns:
        assert (var[a][ac].causality, var[b][bc].causality) == ("output", "input")
        assert var[a][ac].unit == var[b][bc].unit


def test_the_units_have_si_base_exponents(ssd):
    units = {u.get("name"): u.find("ssc:BaseUnit", NS).attrib
             for u in ssd.iterfind("ssd:Units/ssc:Unit", NS)}
    assert units["N.m"] == {"kg": "1", "m": "2", "s": "-2"}
    assert units["kg.m2"] == {"kg": "1", "m": "2"}
    rpm = dict(units["rpm"])
    assert abs(float(rpm.pop("factor")) - np.pi / 30.0) < 1e-15
    assert rpm == {"rad": "1", "s": "-1"}
    used = {t.get("unit") for t in ssd.iter() if t.get("unit")}
    assert used == set(units)


def test_each_component_binds_its_own_parameter_set(ssd, ssvs, models):
    """The short scenario's start values that differ from the FMUs' own (the set-point at
    its hold value), in one set per component holding only names of its FMU (OMSimulator
    stops at the first name a component lacks); no name has its instance's name as a
    segment (OMSimulator's Python API would drop it: motor.J on an instance "motor" is J)."""
    params = {}
    for inst, ssv in ssvs.items():
        assert ssv.get("name") == inst
        for p in ssv.iterfind("ssv:Parameters/ssv:Parameter", NS):
            (t,) = list(p)
            params[inst, p.get("name")] = (t.tag.split("}")[1], float(t.get("value")))
    assert params == {
        (ROTOR, "drive.mode"): ("Integer", 1), (ROTOR, "drive.inertia"): ("Real", 0.02),
        (ROTOR, "load.inertia"): ("Real", 0.3), (ROTOR, "input_speed"): ("Real", 0.0),
        (ROTOR, "input_torque"): ("Real", 0.0), (MOTOR, "motor.speed_input"): ("Integer", 1),
        (MOTOR, "motor.J"): ("Real", 0.02), (MOTOR, "speed_setpoint"): ("Real", 2500.0)}
    names = {i: {v.name for v in md.modelVariables} for i, md in models.items()}
    for inst, name in params:
        assert name in names[inst] and inst not in name.split("."), (inst, name)
    for inst, comp in components(ssd).items():
        (b,) = comp.iterfind("ssd:ParameterBindings/ssd:ParameterBinding", NS)
        assert b.get("source") == ssp.PARAMETER_SETS[inst]
        assert b.get("prefix") is None  # libcosim would ignore one


def test_the_default_experiment_and_the_masters_step_annotations(ssd):
    """The scenario's length; the step for libcosim (OSP) and for OMSimulator's file import
    (OpenModelica: a fixed-step master, without which it cannot add the system)."""
    exp = ssd.find("ssd:DefaultExperiment", NS)
    assert (float(exp.get("startTime")), float(exp.get("stopTime"))) == (0.0, 1.6)
    step = exp.find("ssd:Annotations/ssc:Annotation/osp:Algorithm/osp:FixedStepAlgorithm", NS)
    assert float(step.get("baseStepSize")) == ssp.STEP
    (ann,) = ssd.iterfind("ssd:System/ssd:Annotations/ssc:Annotation", NS)
    assert ann.get("type") == "org.openmodelica"
    master = ann.find("oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster", NS)
    assert master.get("description") == "oms-ma" and float(master.get("stepSize")) == ssp.STEP


def fmpy_parameter_set(archive):
    """The SSD's component bindings as one fmpy ParameterSet of "instance.variable" names,
    as libcosim and OMSimulator apply them (each name is one of its component's)."""
    from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd
    system = read_ssd(str(archive)).system  # validates against the schema too
    out = ParameterSet(name="bindings")
    with zipfile.ZipFile(archive) as z:
        for comp in system.elements:
            md = read_model_description(z.open(comp.source))
            names = {v.name for v in md.modelVariables}
            for binding in comp.parameterBindings:
                for ps in binding.parameterValues:
                    for p in ps.parameters:
                        assert p.name in names, (comp.name, p.name)
                        out.parameters.append(Parameter(name=f"{comp.name}.{p.name}",
                                                        type=p.type, value=p.value))
    return out


@pytest.fixture(scope="module")
def fmpy_run(archive):
    from fmpy.ssp.simulation import simulate_ssp
    return simulate_ssp(str(archive), stop_time=T_RUN, step_size=ssp.STEP,
                        parameter_set=fmpy_parameter_set(archive))


@pytest.fixture(scope="module")
def libcosim_run(archive, fmpy_run):
    """libcosim with the file as it is: its bindings, its step annotation; as many steps as
    FMPy took. The shared outputs by (instance, name)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    log_output_level(CosimLogLevel.ERROR)  # not its info on loading each FMU
    execution = CosimExecution.from_ssp_file(str(archive))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    assert execution.step(len(fmpy_run))
    index = {s.name.decode(): s.index for s in execution.slave_infos()}
    values = {}
    for inst, name in SHARED:
        refs = {v.name.decode(): v.reference for v in execution.slave_variables(index[inst])}
        (values[inst, name],) = observer.last_real_values(index[inst], [refs[name]])
    return execution.status().current_time, values


def test_fmpy_and_libcosim_run_the_system_alike(fmpy_run, libcosim_run):
    t_ns, values = libcosim_run
    n = len(fmpy_run)
    assert n == round(T_RUN / ssp.STEP)
    assert t_ns == n * round(ssp.STEP * 1e9)  # libcosim stepped with the SSD's step
    last = fmpy_run[-1]
    for inst, name in SHARED:
        a, b = float(last[f"{inst}.{name}"]), values[inst, name]
        print(f"{inst}.{name}: FMPy {a!r}, libcosim {b!r}, difference {a - b:.3g}")
        assert abs(a - b) <= 1e-9 * abs(b), (inst, name, a, b)


def test_the_run_is_the_torque_driven_coupling(fmpy_run):
    """Not a run at rest: the parameter set took (torque-driven train, the motor's speed
    from it, the set-point), and the speed exchanged is the train's."""
    speed, shaft = fmpy_run[f"{ROTOR}.drive.speed"], fmpy_run[f"{MOTOR}.shaft_speed"]
    torque, input_torque = fmpy_run[f"{MOTOR}.torque"], fmpy_run[f"{ROTOR}.input_torque"]
    assert np.array_equal(speed, shaft) and np.array_equal(torque, input_torque)
    assert 0.0 < speed[-1] < 2500.0
    assert np.all(np.diff(speed[:200]) > 0.0)


def omsimulator():
    """OMSimulator's Python package, or a skip saying how to get it."""
    return pytest.importorskip(
        "OMSimulator", reason="OMSimulator is not importable: build it from source (docs/"
        "fmu.md, Building OMSimulator) and put the install's lib/x86_64-linux-gnu on "
        "PYTHONPATH")


def _omsimulator_values(archive, temp_dir, crefs):
    """In a child process, so that OMSimulator's crashes fail the test, not the session (a
    name its FMU lacks ends its 3.x Python API in a segmentation fault)."""
    import OMSimulator as oms
    model = oms.SSP(archive, temp_dir=temp_dir).instantiate()
    try:
        model.setResultFile("")  # else it writes model_res.mat into the working directory
        model.setStopTime(T_RUN)
        model.setFixedStepSize(ssp.STEP)  # only once instantiated
        model.initialize()
        model.simulate()
        values = {cref: model.getValue(oms.CRef(ssp.SYSTEM, *cref)) for cref in crefs}
        model.terminate()
    finally:
        model.delete()
    return values


@pytest.fixture(scope="module")
def omsimulator_run(archive, tmp_path_factory):
    """OMSimulator's 3.x Python API with the file as it is (its bindings applied by
    OMSimulator itself); the stop time and the step set as for FMPy, no result file. The
    shared outputs and two parameters by (instance, name)."""
    omsimulator()
    crefs = SHARED + [(MOTOR, "motor.J"), (ROTOR, "drive.inertia")]
    spawn = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=1, mp_context=spawn) as pool:
        return pool.submit(_omsimulator_values, str(archive),
                           str(tmp_path_factory.mktemp("oms")), crefs).result()


def test_omsimulator_runs_the_system_as_fmpy_and_libcosim(fmpy_run, libcosim_run,
                                                           omsimulator_run):
    """OMSimulator applied the parameter sets itself (motor.J kept its name) and gives the
    other masters' result, to the same 1e-9."""
    assert omsimulator_run[MOTOR, "motor.J"] == omsimulator_run[ROTOR, "drive.inertia"] == 0.02
    last, (_, cosim) = fmpy_run[-1], libcosim_run
    for inst, name in SHARED:
        a, b, c = omsimulator_run[inst, name], float(last[f"{inst}.{name}"]), cosim[inst, name]
        print(f"{inst}.{name}: OMSimulator {a!r}, FMPy {b!r}, libcosim {c!r}")
        assert abs(a - b) <= 1e-9 * abs(b) and abs(a - c) <= 1e-9 * abs(c), (inst, name)
