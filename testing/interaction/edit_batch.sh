#!/usr/bin/env bash
# edit_batch.sh HUMAN LOG OUTDIR: `human edit --play LOG --exit` without a display replays the
# log in its private Xvfb, writes the window and the edited model, and leaves no Xvfb behind.
# The log is move_joint.log: the right upper arm ends at rx -15, ry 20, rz 10 degrees.
set -euo pipefail
human=$1 log=$2 out=$3
rm -rf "$out"
mkdir -p "$out"
before=$(pgrep -c -x Xvfb || true)
env -u DISPLAY "$human" edit --play "$log" --exit --screenshot "$out/edit.png" \
  --save-as "$out/edited.json" --slots "$out/slots" --size 960x600
test -s "$out/edit.png" || { echo "FAIL: no screenshot"; exit 1; }
"$human" info "$out/edited.json" > /dev/null || { echo "FAIL: the saved model does not load"; exit 1; }
pose=$(grep -A8 '"name": "right_upper_arm"' "$out/edited.json" | grep '"pose_deg"' | tr -d '[],' |
  awk '{print $2, $3, $4}')
awk -v p="$pose" 'BEGIN { split(p, a, " "); d = (a[1] + 15)^2 + (a[2] - 20)^2 + (a[3] - 10)^2;
  exit !(d < 1e-12) }' || { echo "FAIL: the saved arm's posture is \"$pose\", not -15 20 10"; exit 1; }
after=$(pgrep -c -x Xvfb || true)
[ "$after" -le "$before" ] || { echo "FAIL: an Xvfb was left running"; exit 1; }
echo "ok: replayed, saved the edited model, no Xvfb left"
