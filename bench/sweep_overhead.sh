#!/usr/bin/env bash
# The per-task overhead of the slurm backend against the local one (issue 16): the same sweep
# of N short tasks (tests/data/sweep/tiny.yaml, seeds 1..N, a few seconds each) run by
# `splintr-sim sweep --backend local --jobs J` and by `--backend slurm` on a real single-node
# cluster (scripts/slurm-local, its own state dir and port; stopped at the end), J tasks at a
# time under both (the cluster has this machine's cores). Prints a table: wall time of each
# sweep, seconds per task, and the overhead per task, (slurm wall - local wall) / N; checks
# that every task gave the same score.json under both.
# Usage: bench/sweep_overhead.sh [N=16] [POLL_S=1]   (as root: slurm-local starts daemons)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SIM="$ROOT/build/bin/splintr-sim"
N="${1:-16}"
POLL="${2:-1}"
[ -x "$SIM" ] || { echo "bench/sweep_overhead.sh: $SIM missing: build first (scripts/run or cmake --build build)" >&2; exit 2; }
case "$N" in ''|*[!0-9]*) echo "bench/sweep_overhead.sh: N = $N: must be a whole number of tasks" >&2; exit 2 ;; esac
WORK="$(mktemp -d /tmp/splintr_sweep_overhead_XXXXXX)"
export SPLINTR_SLURM_DIR="$WORK/cluster"
export SPLINTR_SLURM_PORT="${SPLINTR_BENCH_SLURM_PORT:-6937}"
export SPLINTR_SLURM_TIMEOUT=300
cleanup() { "$ROOT/scripts/slurm-local" stop >/dev/null 2>&1 || true; rm -rf "$WORK"; }
trap cleanup EXIT
now() { date +%s.%N; }
jobs="$(env -u OMP_THREAD_LIMIT -u OMP_NUM_THREADS nproc)"

cp "$ROOT/tests/data/sweep/tiny.yaml" "$ROOT/tests/data/sweep/tiny_route.yaml" "$WORK/"
cat >"$WORK/sweep.yaml" <<EOF
scenarios: [tiny.yaml]
seeds: {from: 1, to: $N}
local: {jobs: $jobs}
slurm: {cpus_per_task: 1, mem_per_cpu_mb: 1500, time_limit: "00:20:00", retries: 0, poll_interval_s: $POLL}
EOF

t0="$(now)"
"$ROOT/scripts/slurm-local" start >/dev/null
t1="$(now)"
eval "$("$ROOT/scripts/slurm-local" env)"
"$SIM" sweep "$WORK/sweep.yaml" --out "$WORK/local" --backend local >"$WORK/local.log" 2>&1
t2="$(now)"
"$SIM" sweep "$WORK/sweep.yaml" --out "$WORK/slurm" --backend slurm >"$WORK/slurm.log" 2>&1
t3="$(now)"
same=0
while IFS= read -r line; do
  id="$(sed -E 's/.*"id":"([^"]+)".*/\1/' <<<"$line")"
  cmp -s "$WORK/local/tasks/$id/score.json" "$WORK/slurm/tasks/$id/score.json" && same=$((same + 1))
done <"$WORK/slurm/tasks.jsonl"

awk -v n="$N" -v j="$jobs" -v poll="$POLL" -v start="$(awk -v a="$t0" -v b="$t1" 'BEGIN{print b-a}')" \
    -v l="$(awk -v a="$t1" -v b="$t2" 'BEGIN{print b-a}')" -v s="$(awk -v a="$t2" -v b="$t3" 'BEGIN{print b-a}')" \
    -v same="$same" 'BEGIN {
  printf "sweep overhead: %d tasks of tests/data/sweep/tiny.yaml, %d at a time, squeue poll %s s; slurm-local start %.1f s\n\n", n, j, poll, start
  printf "| backend | tasks | wall (s) | s per task | overhead per task (s) |\n|---|---:|---:|---:|---:|\n"
  printf "| local | %d | %.1f | %.2f | - |\n", n, l, l / n
  printf "| slurm | %d | %.1f | %.2f | %.2f |\n", n, s, s / n, (s - l) / n
  printf "\nscore.json byte for byte the same under both: %d of %d tasks\n", same, n
}'
[ "$same" = "$N" ]
