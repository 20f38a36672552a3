#!/usr/bin/env bash
# export_cli.sh HUMAN MODEL BVH DIR
# human export writes every format for a posture and one file a frame for a BVH range, needs
# no display, and refuses unknown formats and ranges without {frame} (exit 2).
set -uo pipefail
human=$1 model=$2 bvh=$3 dir=$4
. "$(dirname "$0")/xvfb_checks.sh"
rm -rf "$dir" && mkdir -p "$dir"
for ext in obj stl ply vtp glb; do
  env -u DISPLAY "$human" export "$model" -o "$dir/figure.$ext" || fail "export .$ext failed"
  [ -s "$dir/figure.$ext" ] || fail "no figure.$ext"
done
head -c 4 "$dir/figure.glb" | grep -q glTF || fail "figure.glb does not start with glTF"
head -c 3 "$dir/figure.ply" | grep -q ply || fail "figure.ply does not start with ply"
grep -q '^g right_thigh$' "$dir/figure.obj" || fail "figure.obj has no group right_thigh"

env -u DISPLAY "$human" export "$model" --bvh "$bvh" --frames 0:4:2 -o "$dir/walk-{frame}.glb" \
  2>"$dir/stderr.txt" || { cat "$dir/stderr.txt"; fail "export of a BVH range failed"; }
for f in 0 2 4; do [ -s "$dir/walk-$f.glb" ] || fail "no walk-$f.glb"; done
cmp -s "$dir/walk-0.glb" "$dir/walk-4.glb" && fail "frames 0 and 4 gave the same mesh"
grep -q "3 meshes in" "$dir/stderr.txt" || fail "no summary line"

out=$("$human" export "$model" -o "$dir/figure.fbx" 2>&1)
rc=$?
[ "$rc" -eq 2 ] || fail "an unknown format exited with $rc, expected 2"
grep -q "unknown mesh format" <<<"$out" || fail "no message about the format: $out"
out=$("$human" export "$model" --bvh "$bvh" --frames 0:1 -o "$dir/one.obj" 2>&1)
rc=$?
[ "$rc" -eq 2 ] || fail "two frames into one file exited with $rc, expected 2"
grep -q "need a {frame}" <<<"$out" || fail "no message about {frame}: $out"
[ -e "$dir/one.obj" ] && fail "a file was written although the command failed"
left=$(ls -A "$dir" | grep -v -E '^(figure\.(obj|stl|ply|vtp|glb)|walk-[024]\.glb|stderr\.txt)$')
[ -z "$left" ] || fail "files left behind: $left"
echo "ok: five formats, a BVH range, exit 2 for bad requests"
