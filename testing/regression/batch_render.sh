#!/usr/bin/env bash
# batch_render.sh HUMAN MODEL BVH DIR
# A BVH range renders one PNG a frame with one private Xvfb for the whole run; progress goes to
# stderr as plain lines (stderr is a file here), --quiet silences it, and no Xvfb is left.
set -uo pipefail
human=$1 model=$2 bvh=$3 dir=$4
. "$(dirname "$0")/xvfb_checks.sh"
rm -rf "$dir" && mkdir -p "$dir"

env -u DISPLAY "$human" --verbose render "$model" --bvh "$bvh" --frames 3:12:3 \
  -o "$dir/frame-{frame:03}.png" --view front --size 320x240 2>"$dir/stderr.txt"
rc=$?
cat "$dir/stderr.txt"
[ "$rc" -eq 0 ] || fail "human render exited with $rc"
for f in 003 006 009 012; do
  [ -s "$dir/frame-$f.png" ] || fail "no $dir/frame-$f.png"
done
n=$(ls "$dir"/frame-*.png | wc -l)
[ "$n" -eq 4 ] || fail "expected 4 frames, found $n"
starts=$(grep -c "started Xvfb" "$dir/stderr.txt")
[ "$starts" -eq 1 ] || fail "expected one Xvfb for the whole range, saw $starts"
pid=$(xvfb_pid "$dir/stderr.txt")
is_xvfb "$pid" && fail "Xvfb pid $pid is still there"
grep -q "^human: 4/4 frames, [0-9.]* fps, 0:00 left$" "$dir/stderr.txt" ||
  fail "no plain progress line '4/4 frames, N fps, 0:00 left'"
grep -Eq "^human: 4 frames in [0-9.]+ s \([0-9.]+ frames a second\)$" "$dir/stderr.txt" ||
  fail "no summary line"
grep -q $'\r' "$dir/stderr.txt" && fail "carriage returns on a stderr that is not a terminal"
# Different frames give different images.
cmp -s "$dir/frame-003.png" "$dir/frame-012.png" && fail "frames 3 and 12 are the same image"

rm -f "$dir"/frame-*.png
env -u DISPLAY "$human" render "$model" --bvh "$bvh" --frames 0:1 -o "$dir/q-{frame}.png" \
  --view front --size 160x120 --quiet 2>"$dir/quiet.txt"
rc=$?
[ "$rc" -eq 0 ] || fail "human render --quiet exited with $rc"
[ -s "$dir/quiet.txt" ] && { cat "$dir/quiet.txt"; fail "--quiet printed on stderr"; }
[ -s "$dir/q-0.png" ] && [ -s "$dir/q-1.png" ] || fail "--quiet did not write q-0.png and q-1.png"
echo "ok: 4 frames with one Xvfb, plain progress lines, --quiet silent"
