#!/usr/bin/env bash
# Builds target/fmu/DcMotorPI.fmu: the release cdylib of the separate package
# fmu_scripts/dc_motor (built into target/dc_motor/), then its packager, which is the main
# package's fmi::package. `--update-guid` rewrites the motor XML's guid to its content hash
# instead. Other arguments go to package-dc-motor (e.g. --out PATH, or --binary
# win64=path/to/dc_motor_pi.dll for a binary built on another machine).
set -euo pipefail
cd "$(dirname "$0")/dc_motor"
if [ "${1:-}" = "--update-guid" ]; then
  exec cargo run --release --quiet --bin package-dc-motor -- --update-guid
fi
cargo build --release --lib
cargo run --release --quiet --bin package-dc-motor -- "$@"
