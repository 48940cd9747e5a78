"""The motor and the gearbox as one SSP 1.0 system: target/ssp/MotorGearbox.ssp.

Run:  .venv/bin/python -m fmu_scripts.ssp [--out PATH]   (or bash fmu_scripts/build_ssp.sh)
from the repository root; builds the two FMUs when missing (fmu_scripts/hgr/fmu.py).

The archive holds SystemStructure.ssd and, in its resources folder, HelicalGearRotor.fmu,
DcMotorPI.fmu and one parameter set per component, rotor.ssv and dcmotor.ssv. Everything in
the XML is read from the FMUs' own modelDescription.xml: the connectors (names, kinds, types,
units), the unit definitions and the start values the parameter sets leave out. The system
is the two-way coupling of fmu_scripts/cosim_motor.py:
  dcmotor.torque     -> rotor.input_torque
  rotor.drive.speed  -> dcmotor.shaft_speed
Only the connected inputs are connectors: the unconnected ones (the set-point, the load
torques, the rotor's start speed) keep the start values of the FMU or of the parameter set,
because a master drives every input connector it is given (FMPy's simulate_ssp even wires an
unconnected one to the previous connection's source). The set-point is the short scenario's
hold value, 2500 rpm, as a step; the ramp and the load law stay with cosim_motor.py's master.

Three masters read the file as it is written (tests/python/test_ssp.py), which fixes three
choices that SSP alone would leave open:
* each component binds its own parameter set holding only its FMU's names: OMSimulator
  (3.0.0.post114) stops applying a set at the first name the FMU lacks, and libcosim warns
  of each one;
* the motor instance is "dcmotor", not "motor": OMSimulator's 3.x Python API drops every
  segment of a parameter name that equals the instance's name (motor.J would become J), and
  also the segments "model" and "root" of its own paths; parameters() refuses such names;
* the system carries OMSimulator's SimulationInformation annotation (a fixed-step master,
  the step): its file import (the OMSimulator command line, oms_importFile) cannot add the
  system without it. FMPy and libcosim skip it, as OMSimulator and FMPy skip libcosim's.
"""

import argparse
import pathlib
import sys
import xml.etree.ElementTree as ET
import zipfile

from fmu_scripts import cosim_motor
from fmu_scripts.hgr.fmu import ROOT, motor_fmu, rotor_fmu

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
    "oms": "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd",
}
for _prefix, _uri in NS.items():
    ET.register_namespace(_prefix, _uri)  # libcosim and OMSimulator read prefixes literally

SSP = ROOT / "target/ssp/MotorGearbox.ssp"
SYSTEM = "MotorGearbox"
# The archive's resources folder (SSP's place for what the system references).
RESOURCES = "resources"
# The instance names; neither is a segment of its FMU's parameter names (see the docstring).
MOTOR, ROTOR = "dcmotor", "rotor"
# instance name -> the FMU's path inside the archive
SOURCES = {MOTOR: f"{RESOURCES}/DcMotorPI.fmu", ROTOR: f"{RESOURCES}/HelicalGearRotor.fmu"}
# instance name -> its parameter set, holding only that FMU's names
PARAMETER_SETS = {inst: f"{RESOURCES}/{inst}.ssv" for inst in SOURCES}
# (start element, start connector, end element, end connector): cosim_motor.py's exchange
CONNECTIONS = [(MOTOR, "torque", ROTOR, "input_torque"),
               (ROTOR, "drive.speed", MOTOR, "shaft_speed")]
STEP = 1e-4  # cosim_motor.py's communication step [s]
# The segments OMSimulator's 3.x Python API drops from a parameter name besides the instance's
# own (InstantiatedModel.validatePath: its paths are model.root.<instance>).
OMS_PATH = ("model", "root")
# OMSimulator's fixed-step master and its default tolerance (System.h), which also bounds
# its algebraic-loop solver
OMS_MASTER = dict(description="oms-ma", stepSize=repr(STEP), relativeTolerance=repr(1e-4))
KINDS = ("input", "output", "parameter", "calculatedParameter")
TYPES = ("Real", "Integer", "Boolean", "String")
BASE_UNIT_ATTRS = ("kg", "m", "s", "A", "K", "mol", "cd", "rad", "factor", "offset")


def q(prefix, tag):
    return f"{{{NS[prefix]}}}{tag}"


class Model:
    """The variables and unit definitions of one FMU's modelDescription.xml."""

    def __init__(self, fmu):
        with zipfile.ZipFile(fmu) as z:
            root = ET.fromstring(z.read("modelDescription.xml"))
        self.units = {}
        for u in root.iter("Unit"):
            base = u.find("BaseUnit")
            self.units[u.get("name")] = {} if base is None else dict(base.attrib)
        self.variables = {}
        for v in root.iter("ScalarVariable"):
            t = next(c for c in v if c.tag in TYPES + ("Enumeration",))
            self.variables[v.get("name")] = dict(
                causality=v.get("causality", "local"), type=t.tag, unit=t.get("unit"),
                start=t.get("start"))


def scenario_values():
    """The start values cosim_motor.py's short scenario sets, by instance: name -> (type,
    value); the set-point is its hold value."""
    sc = cosim_motor.scenario(short=True)
    rotor_int, rotor_real, motor_int, motor_real = cosim_motor.start_values(sc)
    motor_real = dict(motor_real, speed_setpoint=sc["points"][-1][1])
    return {ROTOR: {**{k: ("Integer", v) for k, v in rotor_int.items()},
                    **{k: ("Real", v) for k, v in rotor_real.items()}},
            MOTOR: {**{k: ("Integer", v) for k, v in motor_int.items()},
                    **{k: ("Real", v) for k, v in motor_real.items()}}}


def _number(kind, text):
    return int(text) if kind == "Integer" else float(text)


def parameters(inst, model):
    """The parameter set of one component: the scenario's values that differ from the FMU's
    start value, as (name, type, value, unit). A name with a segment OMSimulator would drop
    (the instance's name, OMS_PATH) is refused."""
    out = []
    for name, (kind, value) in scenario_values()[inst].items():
        var = model.variables[name]
        if var["type"] != kind or var["causality"] not in ("parameter", "input"):
            raise ValueError(f"{inst}.{name}: {var} cannot take a {kind} start value")
        dropped = set(name.split(".")) & {inst, *OMS_PATH}
        if dropped:
            raise ValueError(f"{inst}.{name}: OMSimulator would drop {sorted(dropped)} from "
                             "the name; rename the instance")
        if var["start"] is not None and _number(kind, var["start"]) == value:
            continue
        out.append((name, kind, value, var["unit"]))
    return out


def connectors(inst, model):
    """Connector rows (name, kind, type, unit) of one component: every output and
    (calculated) parameter, and the inputs the system connects."""
    connected = {c[3] for c in CONNECTIONS if c[2] == inst}
    rows = []
    for name, v in model.variables.items():
        if v["causality"] not in KINDS or (v["causality"] == "input" and name not in connected):
            continue
        if v["type"] not in TYPES:
            raise ValueError(f"{inst}.{name}: type {v['type']} is not mapped")
        rows.append((name, v["causality"], v["type"], v["unit"]))
    return rows


def _units(parent, tag_prefix, names, models):
    """ssc:Unit definitions of names under parent, checked equal across the FMUs."""
    el = ET.SubElement(parent, q(tag_prefix, "Units"))
    for name in sorted(names):
        defs = {tuple(sorted(m.units[name].items())) for m in models.values() if name in m.units}
        if len(defs) != 1:
            raise ValueError(f"unit {name}: defined {len(defs)} ways by the FMUs")
        base = dict(defs.pop())
        unit = ET.SubElement(el, q("ssc", "Unit"), name=name)
        ET.SubElement(unit, q("ssc", "BaseUnit"),
                      {k: base[k] for k in BASE_UNIT_ATTRS if k in base})


def ssd_tree(models, stop_time):
    root = ET.Element(q("ssd", "SystemStructureDescription"), version="1.0", name=SYSTEM)
    system = ET.SubElement(root, q("ssd", "System"), name=SYSTEM,
                           description="DC motor with PI speed control driving the helical "
                           "gear rotor, two-way: torque in, speed back")
    elements = ET.SubElement(system, q("ssd", "Elements"))
    used = set()
    for inst, source in SOURCES.items():
        comp = ET.SubElement(elements, q("ssd", "Component"), name=inst, source=source,
                             type="application/x-fmu-sharedlibrary",
                             implementation="CoSimulation")
        cons = ET.SubElement(comp, q("ssd", "Connectors"))
        for name, kind, typ, unit in connectors(inst, models[inst]):
            c = ET.SubElement(cons, q("ssd", "Connector"), name=name, kind=kind)
            t = ET.SubElement(c, q("ssc", typ))
            if unit:
                t.set("unit", unit)
                used.add(unit)
        bindings = ET.SubElement(comp, q("ssd", "ParameterBindings"))
        ET.SubElement(bindings, q("ssd", "ParameterBinding"), source=PARAMETER_SETS[inst],
                      type="application/x-ssp-parameter-set")
    conns = ET.SubElement(system, q("ssd", "Connections"))
    for a, ac, b, bc in CONNECTIONS:
        ua, ub = models[a].variables[ac]["unit"], models[b].variables[bc]["unit"]
        if ua != ub:
            raise ValueError(f"{a}.{ac} [{ua}] -> {b}.{bc} [{ub}]: units differ")
        ET.SubElement(conns, q("ssd", "Connection"), startElement=a, startConnector=ac,
                      endElement=b, endConnector=bc)
    oms = ET.SubElement(ET.SubElement(system, q("ssd", "Annotations")), q("ssc", "Annotation"),
                        type="org.openmodelica")
    info = ET.SubElement(ET.SubElement(oms, q("oms", "Annotations")),
                         q("oms", "SimulationInformation"))
    ET.SubElement(info, q("oms", "FixedStepMaster"), OMS_MASTER)
    _units(root, "ssd", used, models)
    exp = ET.SubElement(root, q("ssd", "DefaultExperiment"), startTime="0",
                        stopTime=repr(stop_time))
    ann = ET.SubElement(ET.SubElement(exp, q("ssd", "Annotations")), q("ssc", "Annotation"),
                        type="com.opensimulationplatform")
    ET.SubElement(ET.SubElement(ann, q("osp", "Algorithm")), q("osp", "FixedStepAlgorithm"),
                  baseStepSize=repr(STEP))
    return ET.ElementTree(root)


def ssv_tree(inst, model):
    """The parameter set of one component, named after it."""
    root = ET.Element(q("ssv", "ParameterSet"), version="1.0", name=inst)
    params = ET.SubElement(root, q("ssv", "Parameters"))
    used = set()
    for name, kind, value, unit in parameters(inst, model):
        p = ET.SubElement(ET.SubElement(params, q("ssv", "Parameter"), name=name),
                          q("ssv", kind), value=repr(value))
        if kind == "Real" and unit:
            p.set("unit", unit)
            used.add(unit)
    if used:
        _units(root, "ssv", used, {inst: model})
    return ET.ElementTree(root)


def _xml(tree):
    ET.indent(tree)
    return ET.tostring(tree.getroot(), encoding="UTF-8", xml_declaration=True) + b"\n"


def build(out=SSP, rotor=None, motor=None):
    """Writes the SSP archive to out and returns its path; the FMUs default to
    hgr.fmu's rotor_fmu() and motor_fmu() (built when missing)."""
    fmus = {ROTOR: pathlib.Path(rotor or rotor_fmu()), MOTOR: pathlib.Path(motor or motor_fmu())}
    models = {inst: Model(fmus[inst]) for inst in SOURCES}
    stop = cosim_motor.scenario(short=True)["t_end"]
    out = pathlib.Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    stamp = (1980, 1, 1, 0, 0, 0)  # a fixed date: the same inputs give the same bytes
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr(zipfile.ZipInfo("SystemStructure.ssd", stamp), _xml(ssd_tree(models, stop)),
                   zipfile.ZIP_DEFLATED)
        for inst, path in PARAMETER_SETS.items():
            z.writestr(zipfile.ZipInfo(path, stamp), _xml(ssv_tree(inst, models[inst])),
                       zipfile.ZIP_DEFLATED)
        for inst, source in SOURCES.items():
            z.writestr(zipfile.ZipInfo(source, stamp), fmus[inst].read_bytes(),
                       zipfile.ZIP_DEFLATED)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=str(SSP))
    a = ap.parse_args(argv)
    print(f"wrote {build(a.out)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
