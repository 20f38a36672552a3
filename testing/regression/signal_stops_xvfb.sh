#!/usr/bin/env bash
# signal_stops_xvfb.sh HUMAN MODEL DIR TERM|INT|KILL
# Signals human while it renders with its own Xvfb. TERM and INT: human stops and reaps the
# server, then dies of the signal. KILL: the server dies with human (PR_SET_PDEATHSIG). Either
# way no half-written image is left.
set -uo pipefail
human=$1 model=$2 dir=$3 sig=$4
. "$(dirname "$0")/xvfb_checks.sh"
rm -rf "$dir" && mkdir -p "$dir"
png=$dir/out.png

# Many large frames keep human busy long enough to be caught in the middle of rendering. Job
# control puts it in a process group of its own: without it, a background job starts with
# SIGINT ignored, and human (rightly) leaves an ignored signal ignored.
set -m
env -u DISPLAY "$human" --verbose render "$model" -o "$png" --size 2048x2048 \
  --time-frames 1000 2>"$dir/stderr.txt" &
human_pid=$!
for _ in $(seq 600); do
  pid=$(xvfb_pid "$dir/stderr.txt")
  [ -n "$pid" ] && break
  kill -0 "$human_pid" 2>/dev/null || break
  sleep 0.1
done
if [ -z "${pid:-}" ]; then
  kill -KILL "$human_pid" 2>/dev/null
  cat "$dir/stderr.txt"
  fail "human did not report starting an Xvfb"
fi
display=$(xvfb_display "$dir/stderr.txt")
cookie=$(xvfb_cookie "$dir/stderr.txt")
sleep 1  # let it connect and start drawing
kill -0 "$human_pid" 2>/dev/null || fail "human finished before it could be signalled"
kill -"$sig" "$human_pid"
wait "$human_pid"
rc=$?
cat "$dir/stderr.txt"
case $sig in
  TERM) want=143 ;;
  INT) want=130 ;;
  KILL) want=137 ;;
  *) fail "unknown signal $sig" ;;
esac
[ "$rc" -eq "$want" ] || fail "human exited with $rc, expected $want (died of SIG$sig)"

if [ "$sig" = KILL ]; then
  # Nobody reaps for human now; the server must at least have exited.
  for _ in $(seq 100); do
    xvfb_running "$pid" || break
    sleep 0.1
  done
  xvfb_running "$pid" && fail "Xvfb pid $pid outlived the killed human"
  # A killed process cannot clean up: its 0600 cookie file is the one thing it leaves.
  rm -f "$cookie"
else
  is_xvfb "$pid" && fail "Xvfb pid $pid is still there (or unreaped) after SIG$sig"
  check_lock_released "$display" "$pid"
  check_cookie_removed "$cookie"
fi
[ -e "$png" ] && fail "an image was written although rendering was interrupted"
left=$(ls -A "$dir" | grep -v -x stderr.txt)
[ -z "$left" ] || fail "files left behind: $left"
echo "ok: SIG$sig: human exited with $rc and Xvfb pid $pid is gone"
