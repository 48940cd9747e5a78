#!/usr/bin/env bash
# Builds target/ssp/MotorGearbox.ssp, the motor and the gearbox as one SSP 1.0 system
# (fmu_scripts/ssp.py), building target/fmu/HelicalGearRotor.fmu and target/fmu/DcMotorPI.fmu
# first when they are missing. Arguments go to fmu_scripts/ssp.py (e.g. --out PATH).
set -euo pipefail
cd "$(dirname "$0")/.."
source fmu_scripts/venv.sh
[ -f target/fmu/HelicalGearRotor.fmu ] || bash fmu_scripts/build_fmu.sh
[ -f target/fmu/DcMotorPI.fmu ] || bash fmu_scripts/build_motor_fmu.sh
"$VPY" -m fmu_scripts.ssp "$@"
