"""The FMI Cross-Check submission (fmu_scripts/cross_check.py): written twice to the same
bytes, valid for FMPy's vendor-repository validator (fmpy.cross_check.validate_vendor_repo),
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
from fmu_scripts.hgr.fmu import ROOT

M = cross_check.MODEL
CSVS = [f"{M}_in.csv", f"{M}_ref.csv", f"{M}_cmp.csv", f"{M}_ref.opt"]


def write(out, fmu_path):
    subprocess.run([sys.executable, "-m", "fmu_scripts.cross_check", "--out", str(out)],
                   cwd=ROOT, check=True, env={**os.environ, "HGR_FMU": fmu_path},
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return cross_check.model_dir(out, "2.0")


@pytest.fixture(scope="module")
def submission(tmp_path_factory, fmu_path):
    """The submission's root and its model directory."""
    out = tmp_path_factory.mktemp("xc")
    return out, write(out, fmu_path)


def header(path):
    return path.read_text().splitlines()[0].split(",")


def test_layout_and_files(submission, fmu_path):
    _, d = submission
    assert d.parts[-6:] == ("2.0", "cs", "linux64", "HelicalGearRotor", cross_check.crate_version(), M)
    assert sorted(p.name for p in d.iterdir()) == sorted(
        [f"{M}.fmu", *CSVS, "ReadMe.md", "LICENSE.txt"])
    assert (d / f"{M}.fmu").read_bytes() == pathlib.Path(fmu_path).read_bytes()
    assert "MIT OR Apache-2.0" in (d / "LICENSE.txt").read_text()


def test_a_second_run_writes_the_same_bytes(submission, fmu_path, tmp_path):
    _, d = submission
    again = write(tmp_path, fmu_path)
    for name in CSVS:
        assert (again / name).read_bytes() == (d / name).read_bytes(), name


def test_the_vendor_repository_validator_finds_no_problems(submission):
    out, d = submission
    assert validate_test_fmu(str(d)) == []
    fmu_count, result_count, problems = validate_repo(str(out))
    assert (fmu_count, result_count, problems) == (1, 0, [])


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
