"""The FMI 3.0 FMUs (target/fmu/HelicalGearRotor-fmi3.fmu, target/fmu/DcMotorPI-fmi3.fmu,
written beside the 2.0 ones by fmu_scripts/build_fmu.sh and build_motor_fmu.sh): their
modelDescription.xml and terminalsAndIcons/terminalsAndIcons.xml against the FMI 3.0 XSDs
that FMPy ships (lxml), fmpy.validate_fmu without problems, and FMPy's reading of them
against the 2.0 source in the repository.

Run: bash fmu_scripts/test_python.sh (venv, both FMU builds, pytest), or
     .venv/bin/python -m pytest -q tests/python/test_fmi3_xml.py (from the repository root;
     a missing 3.0 FMU is built like the 2.0 ones in conftest.py).
"""

import pathlib
import subprocess
import xml.etree.ElementTree as ET
import zipfile

import fmpy
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu
from lxml import etree

from fmu_scripts.hgr.fmu import ROOT

SCHEMAS = pathlib.Path(fmpy.__file__).parent / "schema" / "fmi3"
# model -> (its build script, its 2.0 modelDescription in the repository)
FMUS = {
    "HelicalGearRotor": ("build_fmu.sh", "modelDescription/modelDescription.xml"),
    "DcMotorPI": ("build_motor_fmu.sh", "fmu_scripts/dc_motor/modelDescription/modelDescription.xml"),
}


def fmi3_fmu(model):
    """target/fmu/<model>-fmi3.fmu, built (with the 2.0 one) when it is missing."""
    path = ROOT / f"target/fmu/{model}-fmi3.fmu"
    if not path.exists():
        subprocess.run(["bash", str(ROOT / "fmu_scripts" / FMUS[model][0])], check=True,
                       stdout=subprocess.DEVNULL)
    return path


@pytest.fixture(scope="module", params=sorted(FMUS))
def fmu3(request):
    """(model name, path of its 3.0 FMU)."""
    return request.param, fmi3_fmu(request.param)


def schema(xsd):
    return etree.XMLSchema(etree.parse(str(SCHEMAS / xsd)))


def entry(fmu, name):
    with zipfile.ZipFile(fmu) as z:
        return z.read(name)


def test_model_description_validates_against_the_fmi3_schema(fmu3):
    _, path = fmu3
    s = schema("fmi3ModelDescription.xsd")
    doc = etree.fromstring(entry(path, "modelDescription.xml"))
    assert s.validate(doc), s.error_log


def test_terminals_validate_against_the_fmi3_schema(fmu3):
    _, path = fmu3
    s = schema("fmi3TerminalsAndIcons.xsd")
    doc = etree.fromstring(entry(path, "terminalsAndIcons/terminalsAndIcons.xml"))
    assert s.validate(doc), s.error_log


def test_validate_fmu_reports_no_problems(fmu3):
    _, path = fmu3
    assert validate_fmu(str(path)) == []


def test_fmpy_reads_the_2_0_source_translated(fmu3):
    """The 3.0 FMU is of the repository's XML (token = its guid: a stale FMU fails here),
    with the same variables, outputs and initial unknowns as FMPy reads them from 2.0."""
    model, path = fmu3
    xml2 = ROOT / FMUS[model][1]
    md2 = read_model_description(str(xml2))
    md3 = read_model_description(str(path))
    assert md3.fmiVersion == "3.0"
    assert md3.instantiationToken == md2.guid == ET.parse(xml2).getroot().get("guid")
    cs = md3.coSimulation
    assert cs.modelIdentifier == model
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert not cs.hasEventMode and not cs.providesIntermediateUpdate
    assert md3.modelExchange is None and md3.scheduledExecution is None
    types = {"Real": "Float64", "Integer": "Int32"}

    def row(v):
        return (v.name, v.valueReference, types.get(v.type, v.type), v.causality,
                v.variability, v.initial, v.unit, v.min, v.max, v.start, v.description)

    assert [row(v) for v in md3.modelVariables] == [row(v) for v in md2.modelVariables]
    for attr in ("outputs", "initialUnknowns"):
        assert [u.variable.valueReference for u in getattr(md3, attr)] == \
               [u.variable.valueReference for u in getattr(md2, attr)], attr
    with zipfile.ZipFile(path) as z:
        assert f"binaries/x86_64-linux/{model}.so" in z.namelist()


def test_terminal_members_are_variables(fmu3):
    _, path = fmu3
    names = {v.name for v in read_model_description(str(path)).modelVariables}
    root = ET.fromstring(entry(path, "terminalsAndIcons/terminalsAndIcons.xml"))
    members = [m.get("variableName") for m in root.iter("TerminalMemberVariable")]
    assert members and set(members) <= names
