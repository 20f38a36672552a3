#!/usr/bin/env bash
# compare_image.sh HUMAN COMPARE MODEL OUT.png BASELINE.png [compare options...]
# Renders `human compare MODEL --image OUT.png` (the surfaces side by side) with human's own
# Xvfb and compares the image with its baseline; the tables go to OUT.txt. A missing baseline
# fails; the candidate stays at OUT.png.
set -euo pipefail
human=$1 compare=$2 model=$3 out=$4 baseline=$5
shift 5
threshold=${HUMAN_IMAGE_THRESHOLD:-0.15}
diff=${out%.png}.diff.png
rm -f "$out" "$diff"
mkdir -p "$(dirname "$out")"
env -u DISPLAY "$human" compare "$model" --image "$out" --repeat 1 "$@" >"${out%.png}.txt"
"$compare" "$out" "$baseline" --threshold "$threshold" --diff "$diff"
