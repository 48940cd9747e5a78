#!/usr/bin/env bash
# The main job of the README's set-up: the paper's case. Builds the library and the FMU, writes the
# structural summary (out/summary.md: geometry, mesh stiffness, natural frequencies,
# static and dynamic stresses) and runs the FMU through fmpy for the paper's figures and
# out/paper_summary.md (python -m fmu_scripts.paper_case: four 8 s runs and a light-load run,
# steady values over the last 2 s; pass --short for a quick run, --horizon S for other run
# lengths), then the rotordynamic analyses beside it (python -m fmu_scripts.rotordynamics:
# damped modes, Campbell, API 684, harmonic response, static diagrams, critical speed map
# in out/rotordynamics/).
set -euo pipefail
cd "$(dirname "$0")/.."
source fmu_scripts/venv.sh
cargo run --release --bin paper_summary > /dev/null
"$VPY" -m fmu_scripts.paper_case "$@"
"$VPY" -m fmu_scripts.rotordynamics > /dev/null
