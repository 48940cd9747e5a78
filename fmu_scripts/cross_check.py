"""An FMI Cross-Check submission of the rotor FMU, in the layout of modelica/fmi-cross-check:

    <out>/fmus/<FMI version>/cs/linux64/HelicalGearRotor/<crate version>/HelicalGearRotor/

Run:  .venv/bin/python -m fmu_scripts.cross_check [--out DIR]   (default target/cross-check)
from the repository root; builds the rotor FMU when missing ($HGR_FMU selects another).

Each model directory holds the FMU, the input (the paper case's 32 Hz torque ripple,
126 N.m +- 12.6 N.m, at the other inputs' start values), the options, the reference made by
FMPy from exactly that input file and those options, the variables to compare, a ReadMe.md
and LICENSE.txt. Both rotor FMUs are submitted, FMI 2.0 and FMI 3.0 (SUBMISSIONS), each under
the cross-check repository's platform name linux64 (the 3.0 FMU's binary folder is the 3.0
platform tuple x86_64-linux). The CSVs are written with Python's shortest round-trip floats,
so a second run (the FMU is deterministic) writes the same bytes.
"""

import argparse
import hashlib
import math
import pathlib
import shutil
import sys
import tomllib
import zipfile

import fmpy
from fmpy import read_model_description, simulate_fmu
from fmpy.util import read_csv

from fmu_scripts.hgr.fmu import ROOT, rotor_fmu, rotor_fmu3

OUT = ROOT / "target/cross-check"
TOOL = "HelicalGearRotor"
MODEL = "HelicalGearRotor"
FMI_TYPE = "cs"
PLATFORM = "linux64"

# (FMI version, function returning the FMU's path, the FMU's folder of the platform's binary).
SUBMISSIONS = [("2.0", rotor_fmu, "linux64"), ("3.0", rotor_fmu3, "x86_64-linux")]

START, STOP, STEP = 0.0, 0.05, 1e-4
REL_TOL = 1e-4
TORQUE, RIPPLE, RIPPLE_HZ = 126.0, 12.6, 32.0
COMPARE = ["gear1.y", "gear1.z", "mesh.force", "output_torque"]


def crate_version():
    with open(ROOT / "Cargo.toml", "rb") as f:
        return tomllib.load(f)["package"]["version"]


def crate_license():
    with open(ROOT / "Cargo.toml", "rb") as f:
        return tomllib.load(f)["package"]["license"]


def model_dir(out, fmi_version):
    return pathlib.Path(out, "fmus", fmi_version, FMI_TYPE, PLATFORM, TOOL, crate_version(), MODEL)


def write_csv(path, names, rows):
    """The cross-check CSV: quoted names in line 1, then unquoted shortest round-trip floats."""
    lines = [",".join(f'"{n}"' for n in names)]
    lines += [",".join(repr(float(x)) for x in row) for row in rows]
    pathlib.Path(path).write_text("\n".join(lines) + "\n")


def input_rows(md):
    """The ripple on input_torque at every communication point; the other inputs at their start."""
    inputs = [v for v in md.modelVariables if v.causality == "input"]
    n = round((STOP - START) / STEP)
    rows = []
    for i in range(n + 1):
        t = START + i / round(1 / STEP)
        row = [t]
        for v in inputs:
            if v.name == "input_torque":
                row.append(TORQUE + RIPPLE * math.sin(2 * math.pi * RIPPLE_HZ * t))
            else:
                row.append(float(v.start))
        rows.append(row)
    return ["time"] + [v.name for v in inputs], rows


def simulate_reference(fmu, in_csv):
    """FMPy's run of the submission: the input file as read back, the options of _ref.opt."""
    return simulate_fmu(str(fmu), fmi_type="CoSimulation", start_time=START, stop_time=STOP,
                        step_size=STEP, output_interval=STEP, input=read_csv(in_csv),
                        output=COMPARE, validate=False)


def reference_rows(result):
    return [tuple(r) for r in result[["time"] + COMPARE]]


def sha256(path):
    return hashlib.sha256(pathlib.Path(path).read_bytes()).hexdigest()


def readme(fmi_version, md, fmu):
    return f"""# {MODEL} FMU

| | |
|-|-|
| Model | {MODEL}: {md.description} |
| FMI version | {fmi_version} |
| FMI type | Co-Simulation |
| Platform | {PLATFORM} |
| Exporting tool | {TOOL} {crate_version()} (Rust; the project's own FMI layer) |
| {"instantiationToken" if fmi_version == "3.0" else "GUID"} | {md.instantiationToken if fmi_version == "3.0" else md.guid} |
| SHA-256 of {MODEL}.fmu | {sha256(fmu)} |
| License | {crate_license()} (LICENSE.txt) |

The model is a helical-gear pair on two 6-DOF Timoshenko shafts on four bearings, with
the time-varying mesh stiffness and eccentric masses, integrated by a fixed-step Newmark
scheme inside each communication step, in the paper's case: 126 N.m at 10,000 rpm,
z1 = 17, z2 = 60. drive.mode is 0 (dynamometer): the master sets input_speed and
input_torque and reads output_torque. ExitInitializationMode returns Warning in this case,
with two logged validity warnings (the static centre-distance growth beyond the working
depth, a static rotation beyond small angles), and the simulation goes on.

## Input

{MODEL}_in.csv gives every input at each {STEP:g} s communication point from {START:g} s
to {STOP:g} s: input_torque = {TORQUE:g} + {RIPPLE:g} sin(2 pi {RIPPLE_HZ:g} t) N.m, the
paper's {RIPPLE_HZ:g} Hz ripple of 10 %, and the other inputs at their start values.
Between the points it is interpolated linearly.

## How the reference was made

{MODEL}_ref.csv is the result of FMPy {fmpy.__version__}'s simulate_fmu with
{MODEL}_in.csv as fmpy.util.read_csv reads it, from {START:g} s to {STOP:g} s with a
communication step and output interval of {STEP:g} s, every parameter at its start
value. Its columns are the variables of {MODEL}_cmp.csv. The FMU's solver is fixed-step
and takes no tolerance: RelTol in {MODEL}_ref.opt is the comparison's. The FMU is
deterministic, and a second run reproduces the reference bit for bit.

Made with `python -m fmu_scripts.cross_check` in the project repository.
"""


def license_text():
    return (f"{MODEL} is licensed under {crate_license()} (SPDX), at the option of the user: "
            "the MIT License (https://opensource.org/licenses/MIT) or the Apache License, "
            "Version 2.0 (https://www.apache.org/licenses/LICENSE-2.0).\n")


def write_submission(out, fmi_version, fmu, binary_folder):
    fmu = pathlib.Path(fmu)
    md = read_model_description(str(fmu))
    if md.fmiVersion != fmi_version:
        raise SystemExit(f"{fmu} is an FMI {md.fmiVersion} FMU, not {fmi_version}")
    if f"binaries/{binary_folder}/{md.coSimulation.modelIdentifier}.so" not in zipfile.ZipFile(fmu).namelist():
        raise SystemExit(f"{fmu} has no {binary_folder} binary")
    d = model_dir(out, fmi_version)
    if d.exists():
        shutil.rmtree(d)
    d.mkdir(parents=True)
    shutil.copyfile(fmu, d / f"{MODEL}.fmu")
    names, rows = input_rows(md)
    write_csv(d / f"{MODEL}_in.csv", names, rows)
    (d / f"{MODEL}_ref.opt").write_text(
        f"StartTime,{START!r}\nStopTime,{STOP!r}\nStepSize,{STEP!r}\nRelTol,{REL_TOL!r}\n")
    (d / f"{MODEL}_cmp.csv").write_text("\n".join(f'"{n}"' for n in COMPARE) + "\n")
    result = simulate_reference(d / f"{MODEL}.fmu", d / f"{MODEL}_in.csv")
    write_csv(d / f"{MODEL}_ref.csv", ["time"] + COMPARE, reference_rows(result))
    (d / "ReadMe.md").write_text(readme(fmi_version, md, fmu))
    (d / "LICENSE.txt").write_text(license_text())
    return d


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=str(OUT), help="the submission's root (default %(default)s)")
    args = ap.parse_args(argv)
    for fmi_version, fmu, binary_folder in SUBMISSIONS:
        print(write_submission(args.out, fmi_version, fmu(), binary_folder))


if __name__ == "__main__":
    sys.exit(main())
