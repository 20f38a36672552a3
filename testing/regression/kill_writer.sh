#!/usr/bin/env bash
# kill_writer.sh HUMAN STRESS MODEL DIR [TIMES [shapes]]
# Kills a process that saves a model over and over (human_save_stress) with SIGKILL at random
# moments, TIMES times; after every kill the model file and its .bak must be whole models
# (human info reads them) and the file must be a version the writer had finished. With
# "shapes", each version also changes the ring count of a segment that standard shapes shape,
# so the model and its standard-shape files are saved together: after every kill they must load
# together (the load finishes a save killed after its check), and the .bak is not read (it is
# the model before, whose shape files have moved on).
set -uo pipefail
human=$1 stress=$2 model=$3 dir=$4 times=${5:-40} mode=${6:-}
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$dir" && mkdir -p "$dir"
target=$dir/model.json
"$stress" "$model" "$target" once $mode || fail "could not write the first version"
kills_mid_save=0
before=$(sed -n 's/^ *"name": "\(.*\)",$/\1/p' "$target" | head -n 1)
for k in $(seq "$times"); do
  "$stress" "$model" "$target" "$k" $mode >"$dir/progress.txt" 2>&1 &
  pid=$!
  # With shapes, a version takes longer to start than the kill's delay (most of all under the
  # sanitizers): wait for the first save to be reported, so that the kill lands in a later one.
  if [ -n "$mode" ]; then
    for _ in $(seq 400); do [ -s "$dir/progress.txt" ] && break; sleep 0.05; done
  fi
  # Between 5 and 60 ms: long enough to be inside some save, not long enough to finish many.
  sleep "0.0$(printf '%02d' $((5 + RANDOM % 55)))"
  kill -KILL "$pid"
  wait "$pid" 2>/dev/null
  # A temporary file left behind means the kill landed inside a save.
  if compgen -G "$dir/*.tmp.*" >/dev/null || compgen -G "$dir/*.saving" >/dev/null ||
     compgen -G "$dir/*.saving-journal" >/dev/null; then
    kills_mid_save=$((kills_mid_save + 1))
  fi
  rm -f "$dir"/*.tmp.*
  # The coarsest surface: info reads the whole model either way, and its surface checks at
  # the default samples would make the 80 reads take most of the test's time.
  "$human" info --json --samples 2 "$target" >"$dir/info.txt" 2>&1 || {
    cat "$dir/info.txt"; fail "after kill $k the model file is not whole"; }
  if [ -z "$mode" ] && [ -e "$target.bak" ]; then
    "$human" info --json --samples 2 "$target.bak" >"$dir/info.txt" 2>&1 || {
      cat "$dir/info.txt"; fail "after kill $k the backup is not whole"; }
  fi
  name=$(sed -n 's/^ *"name": "\(.*\)",$/\1/p' "$target" | head -n 1)
  last=$(tail -n 1 "$dir/progress.txt")
  [ -z "$last" ] && last=-1
  # The file holds what it held before this run, or this run's last reported version, or the
  # one after it (renamed into place, killed before reporting it).
  if [ "$name" != "$before" ] && [ "$name" != "stress $k.$last" ] &&
     [ "$name" != "stress $k.$((last + 1))" ]; then
    fail "after kill $k the file holds '$name'; expected '$before' or run $k's version $last or $((last + 1))"
  fi
  before=$name
done
echo "ok: $times kills ($kills_mid_save inside a save); the file and its backup always whole"
[ "$kills_mid_save" -gt 0 ] || fail "no kill landed inside a save; the test proved nothing"
