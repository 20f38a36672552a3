#!/usr/bin/env bash
# render_compare.sh HUMAN MODEL OUT.png BASELINE.png [render options...]
# Renders MODEL with human's own Xvfb (DISPLAY unset: llvmpipe, the same pixels everywhere) and
# compares the image with its baseline through `human render --reference`, the comparison users
# have. A missing baseline fails; the candidate stays at OUT.png.
set -euo pipefail
human=$1 model=$2 out=$3 baseline=$4
shift 4
threshold=${HUMAN_IMAGE_THRESHOLD:-0.15}
diff=${out%.png}.diff.png
rm -f "$out" "$diff"
mkdir -p "$(dirname "$out")"
env -u DISPLAY "$human" render "$model" -o "$out" "$@" --reference "$baseline" \
  --threshold "$threshold" --diff "$diff"
