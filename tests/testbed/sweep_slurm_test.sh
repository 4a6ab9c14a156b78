#!/usr/bin/env bash
# ctest `testbed_sweep_slurm` (label slurm, issue 16): start a real single-node Slurm cluster
# with scripts/slurm-local (its own state dir and ports, so a cluster the user runs is not
# touched), run the 4-task tiny sweep through the local backend and through the slurm
# backend, check every task finished under both and each score.json is byte for byte the
# same, stop the cluster and check none of the daemons it started is left. Prints the
# timings (cluster start, local sweep, slurm sweep).
# Usage: sweep_slurm_test.sh SOURCE_DIR BIN_DIR
set -euo pipefail
SRC="$1"
BIN="$2"
SIM="$BIN/splintr-sim"
SWEEP="$SRC/tests/data/sweep/tiny_sweep.yaml"
WORK="$(mktemp -d /tmp/splintr_sweep_slurm_XXXXXX)"
export SPLINTR_SLURM_DIR="$WORK/cluster"
export SPLINTR_SLURM_PORT="${SPLINTR_TEST_SLURM_PORT:-6927}"
export SPLINTR_SLURM_TIMEOUT=300
fail() { echo "FAIL: $*" >&2; exit 1; }
now() { date +%s.%N; }
secs() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }

stopped=0
cleanup() {
  if [ "$stopped" = 0 ]; then "$SRC/scripts/slurm-local" stop >/dev/null 2>&1 || true; fi
  rm -rf "$WORK"
}
trap cleanup EXIT

# The cluster.
t0="$(now)"
"$SRC/scripts/slurm-local" start
t1="$(now)"
"$SRC/scripts/slurm-local" start >/dev/null 2>&1 || fail "a second start of a running cluster failed"
eval "$("$SRC/scripts/slurm-local" env)"
declare -A pids
for d in munged slurmctld slurmd; do
  pids[$d]="$(cat "$SPLINTR_SLURM_DIR/run/$d.pid")"
  [ -d "/proc/${pids[$d]}" ] || fail "$d (pid ${pids[$d]}) is not running after start"
done

# The same sweep through both backends.
t2="$(now)"
"$SIM" sweep "$SWEEP" --out "$WORK/local" --backend local --jobs 2 || fail "the local sweep failed"
t3="$(now)"
"$SIM" sweep "$SWEEP" --out "$WORK/slurm" --backend slurm --poll-interval 1 || fail "the slurm sweep failed"
t4="$(now)"

# Every task finished under Slurm with the local backend's score, byte for byte.
n=0
while IFS= read -r line; do
  id="$(sed -E 's/.*"id":"([^"]+)".*/\1/' <<<"$line")"
  [ -s "$WORK/slurm/tasks/$id/score.json" ] || fail "task $id has no score.json under slurm"
  cmp "$WORK/local/tasks/$id/score.json" "$WORK/slurm/tasks/$id/score.json" ||
    fail "task $id: score.json differs between the backends"
  grep -q "=== splintr-sim sweep: slurm job" "$WORK/slurm/tasks/$id/log.txt" || fail "task $id did not run in a Slurm job"
  n=$((n + 1))
done <"$WORK/slurm/tasks.jsonl"
[ "$n" = 4 ] || fail "expected 4 tasks, found $n"
cmp "$WORK/local/tasks.jsonl" "$WORK/slurm/tasks.jsonl" || fail "the backends expanded different tasks"
grep -q -- "--array=0-3" "$WORK/slurm/slurm/sweep.sbatch" || fail "the job script is not a 4-task array"

# A job still running at stop is cancelled with it: no job step outlives the cluster.
marker="$((3000 + RANDOM % 900))"
job="$(sbatch --parsable --output=/dev/null --wrap "exec sleep $marker.5")" || fail "sbatch of the stop probe failed"
for _ in $(seq 60); do
  [ "$(squeue -h -j "$job" -o %T 2>/dev/null)" = RUNNING ] && break
  sleep 0.5
done
[ "$(squeue -h -j "$job" -o %T 2>/dev/null)" = RUNNING ] || fail "the stop probe job $job never ran"
# squeue says RUNNING once the controller has allocated the job, before slurmd's
# step daemon has started the batch script: wait for the process itself.
for _ in $(seq 60); do
  pgrep -f "sleep $marker.5" >/dev/null && break
  sleep 0.5
done
pgrep -f "sleep $marker.5" >/dev/null || fail "the stop probe's process is not visible 30 s after its job ran"

# Stop: exactly the daemons started above, none left, and no job's process.
"$SRC/scripts/slurm-local" stop
if pgrep -f "sleep $marker.5" >/dev/null; then fail "job $job's process outlived slurm-local stop"; fi
stopped=1
for d in munged slurmctld slurmd; do
  p="${pids[$d]}"
  if [ -d "/proc/$p" ] && [ "$(cat "/proc/$p/comm" 2>/dev/null)" = "$d" ]; then fail "$d (pid $p) still runs after stop"; fi
done
if "$SRC/scripts/slurm-local" status >/dev/null 2>&1; then fail "status reports a running cluster after stop"; fi

echo "slurm-local start: $(secs "$t0" "$t1") s"
echo "local sweep (4 tasks, 2 at a time): $(secs "$t2" "$t3") s"
echo "slurm sweep (4 tasks, 2 CPUs): $(secs "$t3" "$t4") s"
echo "per-task overhead of slurm over local: $(awk -v l="$(secs "$t2" "$t3")" -v s="$(secs "$t3" "$t4")" 'BEGIN { printf "%.2f", (s - l) / 4 }') s (wall difference / 4 tasks)"
echo "PASS"
