#!/usr/bin/env bash
# After editing modelDescription/modelDescription.xml: rewrites its guid attribute to the
# content hash and writes docs/variables.md from the variable table.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo run --release --quiet --bin regenerate
