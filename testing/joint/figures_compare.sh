#!/usr/bin/env bash
# figures_compare.sh JOINT_FIGURES COMPARE DATA_DIR OUT_DIR BASELINE_DIR
# Renders the knee figures of thesis chapter 6 (in the program's own Xvfb) and compares each with its
# baseline; a missing baseline fails and leaves the candidate in OUT_DIR.
set -euo pipefail
figures=$1 compare=$2 data=$3 out=$4 baselines=$5
mkdir -p "$out"
env -u DISPLAY "$figures" "$data" "$out"
status=0
for name in figure_6_3_knee_100 figure_6_4_knee_80 figure_6_5_standards; do
  "$compare" "$out/$name.png" "$baselines/$name.png" --threshold "${HUMAN_IMAGE_THRESHOLD:-0.15}" \
    --diff "$out/$name.diff.png" || status=1
done
exit $status
