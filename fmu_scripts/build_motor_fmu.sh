#!/usr/bin/env bash
# Builds target/fmu/DcMotorPI.fmu (FMI 2.0) and target/fmu/DcMotorPI-fmi3.fmu (FMI 3.0, the
# same cdylib): the release cdylib of the workspace member fmu_scripts/dc_motor, then the
# packager `fmi-tools package` twice, the second time with --fmi3. Arguments go to both
# packager runs, an --out X.fmu becoming X-fmi3.fmu for the second (e.g. --out PATH, or
# --binary win64=path/to/dc_motor_pi.dll for a binary built on another machine).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -p dc-motor-pi --lib -p fmi-tools --bin fmi-tools
source fmu_scripts/fmi3_args.sh
fmi3_args "$@"
root=fmu_scripts/dc_motor
lib=target/release/libdc_motor_pi.so
target/release/fmi-tools package --root "$root" --lib "$lib" "$@"
target/release/fmi-tools package --root "$root" --fmi3 --lib "$lib" "${FMI3_ARGS[@]}"
