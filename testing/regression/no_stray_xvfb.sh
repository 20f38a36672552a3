#!/usr/bin/env bash
# no_stray_xvfb.sh HUMAN MODEL DIR WxH
# With DISPLAY unset, human starts its own Xvfb, renders a valid PNG of the requested size, and
# leaves no Xvfb (not even a zombie), no lock file, no cookie file and no temporary file behind.
set -uo pipefail
human=$1 model=$2 dir=$3 size=$4
. "$(dirname "$0")/xvfb_checks.sh"
rm -rf "$dir" && mkdir -p "$dir"
png=$dir/out.png

env -u DISPLAY "$human" --verbose render "$model" -o "$png" --view front --size "$size" \
  2>"$dir/stderr.txt"
rc=$?
cat "$dir/stderr.txt"
[ "$rc" -eq 0 ] || fail "human render exited with $rc"

pid=$(xvfb_pid "$dir/stderr.txt")
display=$(xvfb_display "$dir/stderr.txt")
[ -n "$pid" ] || fail "human did not report the Xvfb it started"
is_xvfb "$pid" && fail "Xvfb pid $pid is still there after human exited"
check_lock_released "$display" "$pid"
check_cookie_removed "$(xvfb_cookie "$dir/stderr.txt")"

[ -f "$png" ] || fail "no $png"
hex() { dd if="$png" bs=1 skip="$1" count="$2" 2>/dev/null | od -An -tx1 | tr -d ' \n'; }
[ "$(hex 0 8)" = 89504e470d0a1a0a ] || fail "$png has no PNG signature"
[ "$(hex 12 4)" = 49484452 ] || fail "$png does not start with an IHDR chunk"
[ "$(tail -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = 49454e44ae426082 ] ||
  fail "$png does not end with an IEND chunk (truncated?)"
got="$((16#$(hex 16 4)))x$((16#$(hex 20 4)))"
[ "$got" = "$size" ] || fail "$png is $got, expected $size"

left=$(ls -A "$dir" | grep -v -x -e out.png -e stderr.txt)
[ -z "$left" ] || fail "files left beside the image: $left"
echo "ok: $png is a ${got} PNG; Xvfb pid $pid on :$display is gone"
