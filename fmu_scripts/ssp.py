"""The motor and the gearbox as one SSP 1.0 system: target/ssp/MotorGearbox.ssp.

Run:  .venv/bin/python -m fmu_scripts.ssp [--out PATH]   (or bash fmu_scripts/build_ssp.sh)
from the repository root; builds the two FMUs when missing (fmu_scripts/hgr/fmu.py).

The archive holds SystemStructure.ssd and, in its resources folder, HelicalGearRotor.fmu,
DcMotorPI.fmu and the parameter set paper_case.ssv. Everything in the
XML is read from the FMUs' own modelDescription.xml: the connectors (names, kinds, types,
units), the unit definitions and the start values the parameter set leaves out. The system
is the two-way coupling of fmu_scripts/cosim_motor.py:
  motor.torque       -> rotor.input_torque
  rotor.drive.speed  -> motor.shaft_speed
Only the connected inputs are connectors: the unconnected ones (the set-point, the load
torques, the rotor's start speed) keep the start values of the FMU or of the parameter set,
because a master drives every input connector it is given (FMPy's simulate_ssp even wires an
unconnected one to the previous connection's source). The set-point is the short scenario's
hold value, 2500 rpm, as a step; the ramp and the load law stay with cosim_motor.py's master.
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
}
for _prefix, _uri in NS.items():
    ET.register_namespace(_prefix, _uri)  # libcosim matches the prefixes literally

SSP = ROOT / "target/ssp/MotorGearbox.ssp"
SYSTEM = "MotorGearbox"
# The archive's resources folder (SSP's place for what the system references).
RESOURCES = "resources"
PARAMETER_SET = f"{RESOURCES}/paper_case.ssv"
# instance name -> the FMU's path inside the archive
SOURCES = {"motor": f"{RESOURCES}/DcMotorPI.fmu", "rotor": f"{RESOURCES}/HelicalGearRotor.fmu"}
# (start element, start connector, end element, end connector): cosim_motor.py's exchange
CONNECTIONS = [("motor", "torque", "rotor", "input_torque"),
               ("rotor", "drive.speed", "motor", "shaft_speed")]
STEP = 1e-4  # cosim_motor.py's communication step [s]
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
    return {"rotor": {**{k: ("Integer", v) for k, v in rotor_int.items()},
                      **{k: ("Real", v) for k, v in rotor_real.items()}},
            "motor": {**{k: ("Integer", v) for k, v in motor_int.items()},
                      **{k: ("Real", v) for k, v in motor_real.items()}}}


def _number(kind, text):
    return int(text) if kind == "Integer" else float(text)


def parameters(models):
    """The parameter set: the scenario's values that differ from the FMU's start value, as
    (name, type, value, unit). One file serves both components, each taking the names it
    has, so a name must belong to one FMU only."""
    out = []
    for inst, values in scenario_values().items():
        model = models[inst]
        for name, (kind, value) in values.items():
            var = model.variables[name]
            if var["type"] != kind or var["causality"] not in ("parameter", "input"):
                raise ValueError(f"{inst}.{name}: {var} cannot take a {kind} start value")
            if var["start"] is not None and _number(kind, var["start"]) == value:
                continue
            others = [i for i in models if i != inst and name in models[i].variables]
            if others:
                raise ValueError(f"{name} is a variable of {inst} and {others}: ambiguous")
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
        ET.SubElement(bindings, q("ssd", "ParameterBinding"), source=PARAMETER_SET,
                      type="application/x-ssp-parameter-set")
    conns = ET.SubElement(system, q("ssd", "Connections"))
    for a, ac, b, bc in CONNECTIONS:
        ua, ub = models[a].variables[ac]["unit"], models[b].variables[bc]["unit"]
        if ua != ub:
            raise ValueError(f"{a}.{ac} [{ua}] -> {b}.{bc} [{ub}]: units differ")
        ET.SubElement(conns, q("ssd", "Connection"), startElement=a, startConnector=ac,
                      endElement=b, endConnector=bc)
    _units(root, "ssd", used, models)
    exp = ET.SubElement(root, q("ssd", "DefaultExperiment"), startTime="0",
                        stopTime=repr(stop_time))
    ann = ET.SubElement(ET.SubElement(exp, q("ssd", "Annotations")), q("ssc", "Annotation"),
                        type="com.opensimulationplatform")
    ET.SubElement(ET.SubElement(ann, q("osp", "Algorithm")), q("osp", "FixedStepAlgorithm"),
                  baseStepSize=repr(STEP))
    return ET.ElementTree(root)


def ssv_tree(models):
    root = ET.Element(q("ssv", "ParameterSet"), version="1.0", name="paper_case")
    params = ET.SubElement(root, q("ssv", "Parameters"))
    used = set()
    for name, kind, value, unit in parameters(models):
        p = ET.SubElement(ET.SubElement(params, q("ssv", "Parameter"), name=name),
                          q("ssv", kind), value=repr(value))
        if kind == "Real" and unit:
            p.set("unit", unit)
            used.add(unit)
    if used:
        _units(root, "ssv", used, models)
    return ET.ElementTree(root)


def _xml(tree):
    ET.indent(tree)
    return ET.tostring(tree.getroot(), encoding="UTF-8", xml_declaration=True) + b"\n"


def build(out=SSP, rotor=None, motor=None):
    """Writes the SSP archive to out and returns its path; the FMUs default to
    hgr.fmu's rotor_fmu() and motor_fmu() (built when missing)."""
    fmus = {"rotor": pathlib.Path(rotor or rotor_fmu()),
            "motor": pathlib.Path(motor or motor_fmu())}
    models = {inst: Model(fmus[inst]) for inst in SOURCES}
    stop = cosim_motor.scenario(short=True)["t_end"]
    out = pathlib.Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    stamp = (1980, 1, 1, 0, 0, 0)  # a fixed date: the same inputs give the same bytes
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr(zipfile.ZipInfo("SystemStructure.ssd", stamp), _xml(ssd_tree(models, stop)),
                   zipfile.ZIP_DEFLATED)
        z.writestr(zipfile.ZipInfo(PARAMETER_SET, stamp), _xml(ssv_tree(models)),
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
