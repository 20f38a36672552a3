#!/usr/bin/env bash
# reference_compare.sh HUMAN MODEL BVH DIR
# --reference: the same render matches (exit 0); another frame differs (exit 1) and leaves a
# difference image; a missing reference is a failed comparison (exit 1) naming it.
set -uo pipefail
human=$1 model=$2 bvh=$3 dir=$4
. "$(dirname "$0")/xvfb_checks.sh"
rm -rf "$dir" && mkdir -p "$dir"
common=(--bvh "$bvh" --view front --size 320x240 --quiet)

env -u DISPLAY "$human" render "$model" "${common[@]}" --frames 10 -o "$dir/base.png" ||
  fail "could not render the reference"
env -u DISPLAY "$human" render "$model" "${common[@]}" --frames 10 -o "$dir/same.png" \
  --reference "$dir/base.png"
rc=$?
[ "$rc" -eq 0 ] || fail "the same frame against its own render exited with $rc, expected 0"
[ -e "$dir/same.diff.png" ] && fail "a difference image was written for a match"

env -u DISPLAY "$human" render "$model" "${common[@]}" --frames 30 -o "$dir/other.png" \
  --reference "$dir/base.png" --threshold 0.5 2>"$dir/stderr.txt"
rc=$?
cat "$dir/stderr.txt"
[ "$rc" -eq 1 ] || fail "another frame against the reference exited with $rc, expected 1"
grep -q "other.png differs from .*base.png: error [0-9.]* > threshold 0.5000" "$dir/stderr.txt" ||
  fail "no message naming both images and the threshold"
[ -s "$dir/other.diff.png" ] || fail "no difference image other.diff.png"

# A huge threshold accepts the other frame.
env -u DISPLAY "$human" render "$model" "${common[@]}" --frames 30 -o "$dir/other2.png" \
  --reference "$dir/base.png" --threshold 1e9
rc=$?
[ "$rc" -eq 0 ] || fail "--threshold 1e9 exited with $rc, expected 0"

env -u DISPLAY "$human" render "$model" "${common[@]}" --frames 10 -o "$dir/x.png" \
  --reference "$dir/missing.png" 2>"$dir/missing.txt"
rc=$?
cat "$dir/missing.txt"
[ "$rc" -eq 1 ] || fail "a missing reference exited with $rc, expected 1"
grep -q "missing.png" "$dir/missing.txt" || fail "the message does not name the missing reference"
echo "ok: match 0, difference 1 with a diff image, missing reference 1"
