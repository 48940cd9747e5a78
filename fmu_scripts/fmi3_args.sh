# Sourced by build_fmu.sh and build_motor_fmu.sh: `fmi3_args ARG...` sets the array
# FMI3_ARGS to the packager arguments of the FMI 3.0 FMU, the same as those of the 2.0 FMU
# except that `--out X.fmu` becomes `--out X-fmi3.fmu` (the packager writes `--out` as given).
fmi3_args() {
  FMI3_ARGS=()
  local prev="" a
  for a in "$@"; do
    if [ "$prev" = "--out" ]; then a="${a%.fmu}-fmi3.fmu"; fi
    FMI3_ARGS+=("$a")
    prev="$a"
  done
}
