#!/usr/bin/env bash
# After editing an FMU's modelDescription/modelDescription.xml: rewrites the guid attribute
# of both FMUs' XML (the rotor's and the DC motor's) to its content hash and writes the
# rotor's docs/variables.md from its variable table (`fmi-tools guid`, `fmi-tools docs`).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet -p fmi-tools --bin fmi-tools
target/release/fmi-tools guid --root .
target/release/fmi-tools guid --root fmu_scripts/dc_motor
target/release/fmi-tools docs --root . --out docs/variables.md
