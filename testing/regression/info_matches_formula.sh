#!/usr/bin/env bash
# info_matches_formula.sh HUMAN MODEL VOLUME AREA TOLERANCE
# Checks that `human info --json` gives the volume and area of a shape known in closed form,
# each within a relative TOLERANCE (the top-level keys: the components carry volumes too).
set -euo pipefail
human=$1 model=$2 volume=$3 area=$4 tol=$5
out=$("$human" info --json "$model")
got_volume=$(printf '%s\n' "$out" | sed -n 's/^  "volume": \([-0-9.e+]*\).*/\1/p')
got_area=$(printf '%s\n' "$out" | sed -n 's/^  "area": \([-0-9.e+]*\).*/\1/p')
check() {
  awk -v name="$1" -v got="$2" -v want="$3" -v tol="$tol" 'BEGIN {
    rel = (got - want) / want; if (rel < 0) rel = -rel
    printf "%s: got %.6g, formula %.6g, relative error %.4f%% (allowed %.2f%%)\n", name, got, want, 100 * rel, 100 * tol
    exit (got == "" || rel > tol) ? 1 : 0 }'
}
check volume "$got_volume" "$volume"
check area "$got_area" "$area"
