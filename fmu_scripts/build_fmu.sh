#!/usr/bin/env bash
# Builds target/fmu/HelicalGearRotor.fmu (FMI 2.0) and target/fmu/HelicalGearRotor-fmi3.fmu
# (FMI 3.0, the same cdylib): the release cdylib, then the Rust packager twice, the second
# time with --fmi3. Extra arguments go to both package-fmu runs, an --out X.fmu becoming
# X-fmi3.fmu for the second (e.g. --resource path/to/paper_case.json, or --binary
# win64=path/to/helical_gear_rotor.dll for a binary built on another machine).
# HGR_EXTRA_BINARIES="win64=a.dll darwin64=b.dylib" (space-separated PLATFORM=PATH, paths
# without spaces) adds one --binary per word.
set -euo pipefail
cd "$(dirname "$0")/.."
extra=()
for b in ${HGR_EXTRA_BINARIES:-}; do
  extra+=(--binary "$b")
done
cargo build --release --lib
source fmu_scripts/fmi3_args.sh
fmi3_args "$@"
cargo run --release --quiet --bin package-fmu -- --lib target/release/libhelical_gear_rotor.so "${extra[@]}" "$@"
cargo run --release --quiet --bin package-fmu -- --fmi3 --lib target/release/libhelical_gear_rotor.so "${extra[@]}" "${FMI3_ARGS[@]}"
