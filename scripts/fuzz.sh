#!/usr/bin/env bash
# Runs every libFuzzer target of a fuzz build for a fixed time; any crash,
# sanitizer report, unexpected exception, hang (10 s an input) or input using
# over 1 GB fails the run, and the input is kept under BUILD_DIR/fuzz-crashes/
# (copy it into tests/fuzz/regressions/<target>/ once fixed: ctest replays
# those in every build).
#   scripts/fuzz.sh [BUILD_DIR [SECONDS [SEED]]]   (defaults: build-fuzz, 15, 0)
# SEED 0 lets libFuzzer pick one (exploration, printed in the logs); CI passes
# a fixed seed so that its run explores the same inputs every time and a
# failure it reports can be reproduced.
# The build: CC=clang CXX=clang++ with -DRGBD_SANITIZE=ON -DRGBD_FUZZ=ON (see
# .ci/run). Seeds: tests/fuzz/seeds, the regressions, and ../shared/data's
# real files when that folder is present.
set -euo pipefail
cd "$(dirname "$0")/.."

build=${1:-build-fuzz}
seconds=${2:-15}
seed=${3:-0}
targets=(ptb_sequence ptb_text tum vot dataset annotation eval_report image)
shared=../shared/data
sep=$'\n--8<--\n'

for t in "${targets[@]}"; do
  if [ ! -x "$build/bin/fuzz_$t" ]; then
    echo "fuzz: $build/bin/fuzz_$t missing (configure with clang, -DRGBD_SANITIZE=ON -DRGBD_FUZZ=ON)" >&2
    exit 1
  fi
done

work="$build/fuzz-corpus"
crashes="$build/fuzz-crashes"
rm -rf "$crashes"
mkdir -p "$crashes"
for t in "${targets[@]}"; do
  mkdir -p "$work/$t"
  cp tests/fuzz/seeds/"$t"/* "$work/$t/"
  if [ -d tests/fuzz/regressions/"$t" ]; then cp tests/fuzz/regressions/"$t"/* "$work/$t/"; fi
done

# Real inputs of the shared fixtures, as the targets' parts (not committed).
if [ -d "$shared" ]; then
  for f in "$shared"/ptb/*/*.txt "$shared"/real/*/*.txt; do
    cp "$f" "$work/ptb_text/shared_$(basename "$(dirname "$f")")_$(basename "$f")"
  done
  for seq in "$shared"/ptb/new_ex_occ4 "$shared"/real/tum_fr1_rpy_carton; do
    name=$(basename "$seq")
    { cat "$seq/frames.json"; printf '%s' "$sep"; cat "$seq/init.txt"; printf '%s' "$sep"
      head -c 8000 "$seq/$name.txt"; } > "$work/ptb_sequence/shared_$name"
  done
  t="$shared/tum-sample"
  { head -c 4000 "$t/rgb.txt"; printf '%s' "$sep"; head -c 4000 "$t/depth.txt"; printf '%s' "$sep"
    head -c 4000 "$t/associations.txt"; } > "$work/tum/shared_tum_sample"
  cp "$shared/ptb/ptb_validation_5.txt" "$work/dataset/shared_list"
  printf '%s' "$sep" >> "$work/dataset/shared_list"
  echo '{"categories": ["human", "occlusion"]}' >> "$work/dataset/shared_list"
fi

run_one() {
  local t=$1
  local log="$crashes/$t.log"
  if "$build/bin/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=1024 \
       -malloc_limit_mb=1024 -max_len=32768 -print_final_stats=1 -seed="$seed" \
       -artifact_prefix="$crashes/$t-" "$work/$t" > "$log" 2>&1; then
    echo "fuzz $t: $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$') inputs, no failure"
  else
    echo "fuzz $t: FAILED (log $log)"
    tail -40 "$log"
    return 1
  fi
}
export -f run_one
export build seconds seed crashes work
# Two at a time, one per core.
printf '%s\n' "${targets[@]}" | xargs -P 2 -I{} bash -c 'run_one {}'
