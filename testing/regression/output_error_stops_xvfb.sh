#!/usr/bin/env bash
# output_error_stops_xvfb.sh HUMAN MODEL DIR
# An output that cannot be written is bad input (exit 2, message naming it), found only after
# rendering: the private Xvfb must still be stopped and reaped on this exception path.
set -uo pipefail
human=$1 model=$2 dir=$3
. "$(dirname "$0")/xvfb_checks.sh"
rm -rf "$dir" && mkdir -p "$dir"
target=$dir/missing-directory/out.png

env -u DISPLAY "$human" --verbose render "$model" -o "$target" --size 320x200 2>"$dir/stderr.txt"
rc=$?
cat "$dir/stderr.txt"
[ "$rc" -eq 2 ] || fail "human render exited with $rc, expected 2"
grep -q "missing-directory/out.png" "$dir/stderr.txt" || fail "the message does not name $target"
pid=$(xvfb_pid "$dir/stderr.txt")
[ -n "$pid" ] || fail "human did not report the Xvfb it started"
is_xvfb "$pid" && fail "Xvfb pid $pid is still there after the failed write"
check_lock_released "$(xvfb_display "$dir/stderr.txt")" "$pid"
check_cookie_removed "$(xvfb_cookie "$dir/stderr.txt")"
echo "ok: exit 2 naming the output; Xvfb pid $pid is gone"
