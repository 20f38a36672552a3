# Helpers shared by the private-X-server tests (sourced).

fail() {
  echo "FAIL: $*"
  exit 1
}

# What human reported with --verbose: "started Xvfb pid N on display :D, cookie in FILE".
xvfb_pid() { sed -n 's/.*started Xvfb pid \([0-9][0-9]*\).*/\1/p' "$1" | head -n 1; }
xvfb_display() { sed -n 's/.*started Xvfb pid [0-9]* on display :\([0-9][0-9]*\).*/\1/p' "$1" | head -n 1; }
xvfb_cookie() { sed -n 's/.*started Xvfb pid .*, cookie in \(.*\)$/\1/p' "$1" | head -n 1; }

# Fails when the cookie file is still there.
check_cookie_removed() {
  [ -n "$1" ] || fail "human did not report its cookie file"
  [ -e "$1" ] && fail "the cookie file $1 was left behind"
  return 0
}

# True while `pid` is an Xvfb process of any state, zombies included.
is_xvfb() { [ "$(cat "/proc/$1/comm" 2>/dev/null)" = Xvfb ]; }
# True while `pid` is an Xvfb that has not exited (zombies do not count).
xvfb_running() {
  is_xvfb "$1" || return 1
  local state
  state=$(sed -n 's/^State:[[:space:]]*\([A-Z]\).*/\1/p' "/proc/$1/status" 2>/dev/null)
  [ "$state" != Z ]
}

# Fails when Xvfb left its lock file for display `d` behind (a new server may own it later).
check_lock_released() {
  local d=$1 pid=$2 lock="/tmp/.X$1-lock"
  if [ -f "$lock" ] && [ "$(tr -d ' \n' <"$lock" 2>/dev/null)" = "$pid" ]; then
    fail "Xvfb pid $pid left $lock behind"
  fi
}
