#!/usr/bin/env bash
# render_bench.sh BUILD_DIR [FRAMES] [WxH] [RUNS]
# `human render` over a BVH range beside its floor, human_render_floor (one fixed mesh of the
# same size in the same view, rendered and written to PNG as many times), both under one Xvfb,
# alternating, RUNS times each. Prints each run and the medians: frames a second over the
# frame loop (wall clock) and CPU seconds of the whole process (less sensitive to other load on
# a shared machine; llvmpipe renders inside the process).
set -euo pipefail
build=$1 frames=${2:-100} size=${3:-640x480} runs=${4:-3}
root=$(cd "$(dirname "$0")/../.." && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
model=$root/data/default.json bvh=$root/data/motion/walk_cmu.bvh
cat >"$dir/run.sh" <<INNER
set -e
for i in \$(seq $runs); do
  /usr/bin/time -f "cpu %U %S" -o "$dir/floor-cpu-\$i" \
    "$build/bin/human_render_floor" "$model" "$bvh" $frames $size "$dir" >"$dir/floor-\$i"
  /usr/bin/time -f "cpu %U %S" -o "$dir/human-cpu-\$i" \
    "$build/bin/human" render "$model" --bvh "$bvh" --frames 0:$((frames - 1)) \
    -o "$dir/frame-{frame}.png" --view perspective --size $size --no-skeleton 2>"$dir/human-\$i"
done
INNER
xvfb-run -a -s "-screen 0 1280x1024x24" bash "$dir/run.sh"
median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
for i in $(seq "$runs"); do
  f=$(sed -n 's/.*: \([0-9.]*\) frames a second.*/\1/p' "$dir/floor-$i")
  h=$(sed -n 's/.*(\([0-9.]*\) frames a second).*/\1/p' "$dir/human-$i" | tail -n 1)
  fc=$(awk '{ print $2 + $3 }' "$dir/floor-cpu-$i")
  hc=$(awk '{ print $2 + $3 }' "$dir/human-cpu-$i")
  echo "run $i: human $h fps ($hc s CPU), floor $f fps ($fc s CPU)"
  echo "$h" >>"$dir/h"; echo "$f" >>"$dir/f"; echo "$hc" >>"$dir/hc"; echo "$fc" >>"$dir/fc"
done
h=$(median <"$dir/h") f=$(median <"$dir/f") hc=$(median <"$dir/hc") fc=$(median <"$dir/fc")
awk -v h="$h" -v f="$f" -v hc="$hc" -v fc="$fc" -v n="$frames" -v s="$size" 'BEGIN {
  printf "median of the runs, %d frames at %s: human render %.1f fps, floor %.1f fps (%.2fx the floor time a frame); CPU %.2f s against %.2f s (%.2fx)\n", n, s, h, f, f / h, hc, fc, hc / fc }'
