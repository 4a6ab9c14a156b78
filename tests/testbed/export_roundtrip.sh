#!/usr/bin/env bash
# Exported runs load back and score the same (issue 19). Runs a shipped scenario (its first
# STOPS stops; 0 = whole) with export frames, exports it in the TUM RGB-D layout, maps the
# export with `splintr slam --tum` (the export's splintr_config.yaml: the run's configuration
# and views per step), scores that map with `splintr score` against the export's truth.json,
# and requires the run's score.json, score_nodes.json and events.jsonl byte for byte, and the
# same map (map.dot without the thumbnails' paths). With RUN_DIR (a finished run of SCENARIO
# with export_frames on, e.g. the scenario suite's) that run is used and STOPS ignored. Usage:
#   export_roundtrip.sh SOURCE_DIR BIN_DIR SCENARIO STOPS WORK_DIR [RUN_DIR]
set -euo pipefail
src=$1 bin=$2 scenario=$3 stops=$4 work=$5 given_run=${6:-}
export OMP_THREAD_LIMIT=1
rm -rf "$work"
mkdir -p "$work"
if [ -n "$given_run" ]; then
  run=$given_run
else
  run=$work/run
  set +e
  "$bin/splintr-sim" run "$src/scenarios/$scenario.yaml" --out "$run" --quiet \
    --set max_stops="$stops" --set export_frames=true > "$work/run.log" 2>&1
  rc=$?
  set -e
  # A run whose expectations fail on a shortened route exits 1 with its score written.
  if [ "$rc" -ne 0 ] && { [ "$rc" -ne 1 ] || [ ! -f "$run/score.json" ]; }; then
    cat "$work/run.log" >&2
    echo "export_roundtrip: the run failed (exit $rc)" >&2
    exit 1
  fi
fi
"$bin/splintr-sim" export "$run" --format tum-rgbd --out "$work/tum"
"$bin/splintr" slam --tum "$work/tum" --config "$work/tum/splintr_config.yaml" --out "$work/slam" > "$work/slam.log"
"$bin/splintr" score --run "$work/slam" --truth "$work/tum/truth.json" > "$work/score.log"
fail=0
for f in score.json score_nodes.json events.jsonl; do
  if ! cmp -s "$run/$f" "$work/slam/$f"; then
    echo "export_roundtrip: $scenario: $f differs between the run and its export mapped again" >&2
    diff <(head -c 2000 "$run/$f") <(head -c 2000 "$work/slam/$f") >&2 || true
    fail=1
  fi
done
strip() { sed 's/, thumbnail="[^"]*"//' "$1"; }
if ! diff <(strip "$run/map.dot") <(strip "$work/slam/map.dot") >&2; then
  echo "export_roundtrip: $scenario: the maps differ" >&2
  fail=1
fi
steps=$(wc -l < "$run/events.jsonl")
frames=$(grep -vc '^#' "$work/tum/rgb.txt")
echo "export_roundtrip: $scenario: $steps steps, $frames frames exported, map and score.json the same: $([ $fail = 0 ] && echo yes || echo NO)"
exit $fail
