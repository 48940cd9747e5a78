#!/usr/bin/env bash
# Builds target/fmu/HelicalGearRotor.fmu (FMI 2.0) and target/fmu/HelicalGearRotor-fmi3.fmu
# (FMI 3.0, the same cdylib): the release cdylib, then the packager `fmi-tools package`
# twice, the second time with --fmi3. Extra arguments go to both packager runs, an
# --out X.fmu becoming X-fmi3.fmu for the second (e.g. --resource path/to/paper_case.json,
# or --binary win64=path/to/helical_gear_rotor.dll for a binary built on another machine).
# HGR_EXTRA_BINARIES="win64=a.dll darwin64=b.dylib" (space-separated PLATFORM=PATH, paths
# without spaces) adds one --binary per word.
set -euo pipefail
cd "$(dirname "$0")/.."
extra=()
for b in ${HGR_EXTRA_BINARIES:-}; do
  extra+=(--binary "$b")
done
cargo build --release -p helical-gear-rotor --lib -p fmi-tools --bin fmi-tools
source fmu_scripts/fmi3_args.sh
fmi3_args "$@"
lib=target/release/libhelical_gear_rotor.so
target/release/fmi-tools package --root . --lib "$lib" "${extra[@]}" "$@"
target/release/fmi-tools package --root . --fmi3 --lib "$lib" "${extra[@]}" "${FMI3_ARGS[@]}"
