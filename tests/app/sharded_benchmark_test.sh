#!/usr/bin/env bash
# scripts/sharded_benchmark.sh on a small randomized dataset: 3 shards run
# at once, then merged, give the same results files and the same category
# table as one unsharded track + eval; a shard missing its scores stops the
# merge with its name. Usage: sharded_benchmark_test.sh RGBDTRACK SOURCE_DIR WORK
set -euo pipefail
bin=$1 src=$2 work=$3/sharded_benchmark
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
"$bin" synth --random 5 --seed 7 --frames 12 --out "$work/data" > /dev/null
export RGBDTRACK=$bin
"$src/scripts/sharded_benchmark.sh" local 3 "$work/data" kcf,rgb "$work/sharded" 2 \
  > "$work/local.log" 2>&1 || { cat "$work/local.log"; fail "local run"; }
for i in 1 2 3; do
  grep -q "^shard $i/3: fps: " "$work/local.log" || fail "no line for shard $i/3"
done
"$bin" track --tracker kcf,rgb --dataset "$work/data" --out "$work/whole/results" \
  --threads 2 > /dev/null
"$bin" eval --dataset "$work/data" --results "$work/whole/results" --trackers kcf,rgb \
  --csv "$work/whole/table.csv" > /dev/null
diff -r "$work/whole/results" "$work/sharded/results" || fail "sharded results differ"
cmp "$work/whole/table.csv" "$work/sharded/table.csv" || fail "merged table differs"
[ -s "$work/sharded/report.json" ] || fail "no report.json"
# Each sequence in exactly one shard: 5 sequences over 3 shards are 2 + 2 + 1.
n=$(ls "$work/sharded/results/kcf" | wc -l)
[ "$n" = 5 ] || fail "$n results files, expected 5"
rm "$work/sharded/shards/2.json"
if out=$("$src/scripts/sharded_benchmark.sh" merge 3 "$work/sharded" 2>&1); then
  fail "merge without shard 2 succeeded"
fi
case "$out" in *"shard 2/3"*) ;; *) fail "message does not name shard 2: $out" ;; esac
echo "sharded benchmark: 3 shards merged = one run"
