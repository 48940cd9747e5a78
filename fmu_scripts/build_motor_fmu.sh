#!/usr/bin/env bash
# Builds target/fmu/DcMotorPI.fmu (FMI 2.0) and target/fmu/DcMotorPI-fmi3.fmu (FMI 3.0, the
# same cdylib): the release cdylib of the separate package fmu_scripts/dc_motor (built into
# target/dc_motor/), then its packager, which is the main package's fmi::package, twice, the
# second time with --fmi3. `--update-guid` rewrites the motor XML's guid to its content hash
# instead. Other arguments go to both package-dc-motor runs, an --out X.fmu becoming
# X-fmi3.fmu for the second (e.g. --out PATH, or --binary
# win64=path/to/dc_motor_pi.dll for a binary built on another machine).
set -euo pipefail
cd "$(dirname "$0")/dc_motor"
if [ "${1:-}" = "--update-guid" ]; then
  exec cargo run --release --quiet --bin package-dc-motor -- --update-guid
fi
cargo build --release --lib
source ../fmi3_args.sh
fmi3_args "$@"
cargo run --release --quiet --bin package-dc-motor -- "$@"
cargo run --release --quiet --bin package-dc-motor -- --fmi3 "${FMI3_ARGS[@]}"
