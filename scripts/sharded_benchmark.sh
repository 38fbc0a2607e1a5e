#!/usr/bin/env bash
# A benchmark split into shards, for several processes on one machine or an
# array job on a cluster: each shard tracks and scores its own sequences
# (sequence k of the manifest is in shard k mod N + 1), then one step merges
# the shards' scores into the report a single run would give.
#
#   sharded_benchmark.sh shard I N DATASET TRACKERS OUT   # shard I of N (1-based)
#   sharded_benchmark.sh merge N OUT                      # OUT/report.json, OUT/table.csv
#   sharded_benchmark.sh local N DATASET TRACKERS OUT [JOBS]
#                                                         # all N shards here, JOBS at once
#                                                         # (GNU parallel if installed,
#                                                         # else xargs -P), then merge
#
# Results go to OUT/results/<tracker>/<seq>.txt, shard scores to
# OUT/shards/I.json. RGBDTRACK names the binary (default: build/bin/rgbdtrack
# beside this script, else rgbdtrack on PATH). On Slurm, for 16 shards:
#
#   jid=$(sbatch --parsable --array=1-16 --cpus-per-task=1 --wrap \
#     'scripts/sharded_benchmark.sh shard $SLURM_ARRAY_TASK_ID 16 data/test rgbdocc,csrt out')
#   sbatch --dependency=afterok:$jid --wrap 'scripts/sharded_benchmark.sh merge 16 out'
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
if [ -z "${RGBDTRACK:-}" ]; then
  if [ -x "$here/../build/bin/rgbdtrack" ]; then RGBDTRACK=$here/../build/bin/rgbdtrack
  else RGBDTRACK=rgbdtrack; fi
fi
usage() { sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }

run_shard() {  # I N DATASET TRACKERS OUT
  local i=$1 n=$2 dataset=$3 trackers=$4 out=$5
  mkdir -p "$out/shards"
  # One thread a shard: the shards are the parallelism.
  local log=$out/shards/$i
  "$RGBDTRACK" track --tracker "$trackers" --dataset "$dataset" --out "$out/results" \
    --shard "$i/$n" --threads 1 > "$log.track.log" 2>&1 || { cat "$log.track.log" >&2; exit 1; }
  "$RGBDTRACK" eval --dataset "$dataset" --results "$out/results" \
    --trackers "$trackers" --shard "$i/$n" --out-shard "$out/shards/$i.json" \
    --threads 1 > "$log.eval.log" 2>&1 || { cat "$log.eval.log" >&2; exit 1; }
  echo "shard $i/$n: $(tail -n 1 "$out/shards/$i.track.log")"
}

merge() {  # N OUT
  local n=$1 out=$2 files=()
  for ((i = 1; i <= n; ++i)); do
    [ -f "$out/shards/$i.json" ] || { echo "shard $i/$n has no $out/shards/$i.json" >&2; exit 1; }
    files+=("$out/shards/$i.json")
  done
  "$RGBDTRACK" eval --merge "${files[@]}" --json "$out/report.json" --csv "$out/table.csv"
}

[ $# -ge 1 ] || usage
command=$1; shift
case "$command" in
  shard) [ $# -eq 5 ] || usage; run_shard "$@" ;;
  merge) [ $# -eq 2 ] || usage; merge "$@" ;;
  local)
    [ $# -ge 4 ] && [ $# -le 5 ] || usage
    n=$1 dataset=$2 trackers=$3 out=$4 jobs=${5:-$(nproc)}
    export RGBDTRACK
    if command -v parallel > /dev/null; then
      parallel --will-cite --halt now,fail=1 -j "$jobs" "$0" shard {} "$n" "$dataset" \
        "$trackers" "$out" ::: $(seq 1 "$n")
    else
      seq 1 "$n" | xargs -P "$jobs" -I{} "$0" shard {} "$n" "$dataset" "$trackers" "$out"
    fi
    merge "$n" "$out" ;;
  *) usage ;;
esac
