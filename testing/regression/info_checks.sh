#!/usr/bin/env bash
# info_checks.sh HUMAN REFERENCE MODEL OUT --posture FILE
# info_checks.sh HUMAN REFERENCE MODEL OUT --bvh FILE RANGE FRAME...
# Runs `human info --json` on the posture or the BVH range, has REFERENCE (info_checks_reference)
# compare its surface checks with the library's (FRAME... are the frames RANGE must give), and
# checks the text output: every measure's line for a posture, one line a frame and the worst.
set -euo pipefail
human=$1 reference=$2 model=$3 out=$4 mode=$5 file=$6
shift 6
mkdir -p "$(dirname "$out")"
fail() { echo "FAIL: $*"; exit 1; }
if [ "$mode" = --posture ]; then
  "$human" info "$model" --posture "$file" --json --quiet >"$out.json"
  "$reference" "$model" "$out.json" --posture "$file"
  text=$("$human" info "$model" --posture "$file" --quiet)
  printf '%s\n' "$text"
  for label in volume components "boundary edges" non-manifold self-crossing "seam normal jump" \
    "control points"; do
    grep -q "^$label " <<<"$text" || fail "no '$label' line"
  done
  json_components=$(sed -n 's/^  "components": \([0-9]*\),$/\1/p' "$out.json")
  text_components=$(sed -n 's/^components  *\([0-9]*\) .*/\1/p' <<<"$text")
  [ -n "$json_components" ] && [ "$json_components" = "$text_components" ] ||
    fail "components: text '$text_components', JSON '$json_components'"
else
  range=$1
  shift
  "$human" info "$model" --bvh "$file" --frames "$range" --json --quiet >"$out.json"
  "$reference" "$model" "$out.json" --bvh "$file" "$@"
  text=$("$human" info "$model" --bvh "$file" --frames "$range" --quiet)
  printf '%s\n' "$text"
  got=$(grep -cE '^ *[0-9]+ +[0-9]+ ' <<<"$text" || true)
  [ "$got" -eq $# ] || fail "$got frame lines, expected $#"
  grep -qE '^worst +[0-9]+ ' <<<"$text" || fail "no worst line"
fi
echo "ok: human info $mode agrees with the library"
