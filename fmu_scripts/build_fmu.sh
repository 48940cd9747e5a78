#!/usr/bin/env bash
# Builds target/fmu/HelicalGearRotor.fmu: the release cdylib, then the Rust packager.
# Extra arguments go to package-fmu (e.g. --resource path/to/paper_case.json, or
# --binary win64=path/to/helical_gear_rotor.dll for a binary built on another machine).
# HGR_EXTRA_BINARIES="win64=a.dll darwin64=b.dylib" (space-separated PLATFORM=PATH, paths
# without spaces) adds one --binary per word.
set -euo pipefail
cd "$(dirname "$0")/.."
extra=()
for b in ${HGR_EXTRA_BINARIES:-}; do
  extra+=(--binary "$b")
done
cargo build --release --lib
cargo run --release --quiet --bin package-fmu -- --lib target/release/libhelical_gear_rotor.so "${extra[@]}" "$@"
