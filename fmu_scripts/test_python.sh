#!/usr/bin/env bash
# FMPy checks of the packaged FMUs: sets up .venv (fmu_scripts/venv.sh), builds
# target/fmu/HelicalGearRotor.fmu and target/fmu/DcMotorPI.fmu with their FMI 3.0 twins
# (*-fmi3.fmu) and from the 2.0 ones target/ssp/MotorGearbox.ssp, runs tests/python (the
# rotor FMU, the 3.0 FMUs, the spectral-line estimator, the paper-case report, the Dask
# sweeps, the motor co-simulation, the SSP system, the cross-check submission) from the
# repository root, where `python -m pytest` imports the package fmu_scripts.
set -euo pipefail
cd "$(dirname "$0")/.."
source fmu_scripts/venv.sh
bash fmu_scripts/build_fmu.sh
bash fmu_scripts/build_motor_fmu.sh
bash fmu_scripts/build_ssp.sh
"$VPY" -m pytest -q tests/python "$@"
