#!/usr/bin/env bash
# expect_exit.sh CODE REGEX [--not REGEX] -- COMMAND...
# Runs COMMAND; passes when it exits with CODE and its stdout+stderr match REGEX (extended) and,
# with --not, do not match the second REGEX.
set -uo pipefail
want=$1 regex=$2
shift 2
not=""
if [ "${1:-}" = --not ]; then not=$2; shift 2; fi
[ "${1:-}" = -- ] && shift
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out"
if [ "$rc" -ne "$want" ]; then
  echo "FAIL: expected exit code $want, got $rc"
  exit 1
fi
if ! grep -Eq -- "$regex" <<<"$out"; then
  echo "FAIL: expected the output to match /$regex/"
  exit 1
fi
if [ -n "$not" ] && grep -Eq -- "$not" <<<"$out"; then
  echo "FAIL: expected the output not to match /$not/"
  exit 1
fi
echo "ok: exit code $rc, output matches /$regex/"
