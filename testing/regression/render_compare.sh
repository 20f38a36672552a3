#!/usr/bin/env bash
# render_compare.sh HUMAN COMPARE MODEL OUT.png BASELINE.png [render options...]
# Renders MODEL with human's own Xvfb (DISPLAY unset: llvmpipe, the same pixels everywhere) and
# compares the image with its baseline. A missing baseline fails; the candidate stays at OUT.png.
set -euo pipefail
human=$1 compare=$2 model=$3 out=$4 baseline=$5
shift 5
threshold=${HUMAN_IMAGE_THRESHOLD:-0.15}
diff=${out%.png}.diff.png
rm -f "$out" "$diff"
mkdir -p "$(dirname "$out")"
env -u DISPLAY "$human" render "$model" -o "$out" "$@"
"$compare" "$out" "$baseline" --threshold "$threshold" --diff "$diff"
