#!/usr/bin/env bash
# The project's one test command (the README's set-up, docs/testing.md): every Rust test of
# the workspace (the rotor, the FMI crates, the DC motor), then the FMPy tests of both
# packaged FMUs and of their co-simulation (fmu_scripts/test_python.sh: venv, FMU builds,
# pytest).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --release --workspace
bash fmu_scripts/test_python.sh
