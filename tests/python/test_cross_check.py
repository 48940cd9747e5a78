"""The FMI Cross-Check submission (fmu_scripts/cross_check.py) of both rotor FMUs, FMI 2.0
and FMI 3.0: written twice to the same bytes, valid for FMPy's vendor-repository validator
(fmpy.cross_check.validate_vendor_repo; FMPy 0.3.32 checks the 2.0 directory only, so the
3.0 one is held to the same rules by the tests below),
within the submission rules that validator leaves out, and reproduced bit for bit by a
second run of the FMU as FMPy's cross-check importer runs it (the validator only reads the
files: it does not simulate a test FMU)."""

import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.cross_check.validate_vendor_repo import validate_repo, validate_test_fmu
from fmpy.util import read_csv, read_ref_opt_file

from fmu_scripts import cross_check
from fmu_scripts.hgr.fmu import ROOT, rotor_fmu3

M = cross_check.MODEL
CSVS = [f"{M}_in.csv", f"{M}_ref.csv", f"{M}_cmp.csv", f"{M}_ref.opt"]


VERSIONS = ["2.0", "3.0"]


def write(out, fmu_path):
    subprocess.run([sys.executable, "-m", "fmu_scripts.cross_check", "--out", str(out)],
                   cwd=ROOT, check=True, env={**os.environ, "HGR_FMU": fmu_path},
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return out


@pytest.fixture(scope="module")
def written(tmp_path_factory, fmu_path):
    """The submission's root."""
    return write(tmp_path_factory.mktemp("xc"), fmu_path)


@pytest.fixture(params=VERSIONS)
def submission(request, written):
    """The submission's root and the model directory of one FMI version."""
    return written, cross_check.model_dir(written, request.param)


def fmu_of(version, fmu_path):
    return fmu_path if version == "2.0" else str(rotor_fmu3())


def header(path):
    return path.read_text().splitlines()[0].split(",")


def test_layout_and_files(submission, fmu_path):
    _, d = submission
    version = d.parts[-6]
    assert d.parts[-6:] == (version, "cs", "linux64", "HelicalGearRotor", cross_check.crate_version(), M)
    assert sorted(p.name for p in d.iterdir()) == sorted(
        [f"{M}.fmu", *CSVS, "ReadMe.md", "LICENSE.txt"])
    fmu = fmu_of(version, fmu_path)
    assert (d / f"{M}.fmu").read_bytes() == pathlib.Path(fmu).read_bytes()
    assert read_model_description(str(d / f"{M}.fmu")).fmiVersion == version
    assert "MIT OR Apache-2.0" in (d / "LICENSE.txt").read_text()


def test_a_second_run_writes_the_same_bytes(submission, fmu_path, tmp_path):
    _, d = submission
    again = cross_check.model_dir(write(tmp_path, fmu_path), d.parts[-6])
    for name in CSVS:
        assert (again / name).read_bytes() == (d / name).read_bytes(), name


def test_the_vendor_repository_validator_finds_no_problems(submission):
    out, d = submission
    assert validate_test_fmu(str(d)) == []
    # the repository walk counts both FMUs and checks the 2.0 one (FMPy 0.3.32 skips 3.0:
    # validate_test_fmu above is the check of each)
    fmu_count, result_count, problems = validate_repo(str(out))
    assert (fmu_count, result_count, problems) == (2, 0, [])


def test_the_rules_the_validator_leaves_out(submission):
    # FMI-CROSS-CHECK-RULES.md 9.1.4 and appendix B: quoted names, time first and rising,
    # the inputs of the model description, at most 10 reference variables, outputs only,
    # the reference from StartTime to StopTime.
    _, d = submission
    md = read_model_description(str(d / f"{M}.fmu"))
    causality = {v.name: v.causality for v in md.modelVariables}
    opt = read_ref_opt_file(str(d / f"{M}_ref.opt"))
    for name in (f"{M}_in.csv", f"{M}_ref.csv"):
        names = header(d / name)
        assert all(n.startswith('"') and n.endswith('"') for n in names), name
        assert names[0] == '"time"', name
        t = read_csv(d / name)["time"]
        assert np.all(np.diff(t) > 0), name
        assert (t[0], t[-1]) == (opt["StartTime"], opt["StopTime"]), name
    inputs = [n.strip('"') for n in header(d / f"{M}_in.csv")[1:]]
    assert inputs == [n for n, c in causality.items() if c == "input"]
    ref = [n.strip('"') for n in header(d / f"{M}_ref.csv")[1:]]
    assert ref == [n.strip('"') for n in (d / f"{M}_cmp.csv").read_text().split()]
    assert 0 < len(ref) <= 10 and all(causality[n] == "output" for n in ref)
    assert (opt["StepSize"], opt["StopTime"] - opt["StartTime"]) == (1e-4, 0.05)
    u = read_csv(d / f"{M}_in.csv")
    assert np.allclose(u["input_torque"], 126.0 + 12.6 * np.sin(2 * np.pi * 32.0 * u["time"]),
                       rtol=0, atol=1e-12)


def test_a_second_simulation_reproduces_the_reference_bit_for_bit(submission):
    # As fmpy.cross_check's importer runs a test FMU: the _ref.opt step and stop time, the
    # _in.csv input, the _ref.csv variables.
    _, d = submission
    opt = read_ref_opt_file(str(d / f"{M}_ref.opt"))
    ref = read_csv(d / f"{M}_ref.csv")
    res = simulate_fmu(str(d / f"{M}.fmu"), validate=False, step_size=opt["StepSize"],
                       stop_time=opt["StopTime"], input=read_csv(d / f"{M}_in.csv"),
                       output=list(ref.dtype.names[1:]))
    assert res.dtype.names == ref.dtype.names
    for name in ref.dtype.names:
        assert np.array_equal(res[name], ref[name]), name
    assert np.ptp(ref["mesh.force"]) > 0, "the reference responds to the ripple"


def test_the_2_0_and_3_0_references_are_the_same_bytes(written):
    """One library behind both ABIs: the same inputs give the same reference."""
    d2, d3 = (cross_check.model_dir(written, v) for v in VERSIONS)
    for name in CSVS:
        assert (d2 / name).read_bytes() == (d3 / name).read_bytes(), name
