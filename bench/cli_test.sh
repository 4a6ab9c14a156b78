#!/bin/bash
# The benchmarks' command line (bench/common/bench_args.h): --help prints a usage line and
# exits 0; an unknown flag and a bad number are each one line on stderr naming the argument,
# exit 2, before any measurement runs. Usage: cli_test.sh BIN_DIR
set -u
bin="$1"
failed=0
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

fail() {
  echo "FAIL: $*"
  failed=1
}

# expect_help BENCH
expect_help() {
  local b="$1"
  timeout 30 "$bin/$b" --help >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  [ "$rc" = 0 ] || fail "$b --help: exit $rc, not 0"
  head -1 "$tmp/out" | grep -q "^usage: $b" || fail "$b --help: no usage line: $(head -1 "$tmp/out")"
}

# expect_bad BENCH NEEDLE ARGS...: exit 2, exactly one stderr line holding NEEDLE, nothing on stdout.
expect_bad() {
  local b="$1" needle="$2"
  shift 2
  timeout 30 "$bin/$b" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  [ "$rc" = 2 ] || fail "$b $*: exit $rc, not 2 ($(head -c 300 "$tmp/err"))"
  [ "$(wc -l <"$tmp/err")" = 1 ] || fail "$b $*: $(wc -l <"$tmp/err") lines on stderr, not 1: $(head -c 300 "$tmp/err")"
  grep -qF -- "$needle" "$tmp/err" || fail "$b $*: stderr does not name '$needle': $(cat "$tmp/err")"
  [ ! -s "$tmp/out" ] || fail "$b $*: printed on stdout (a measurement ran?): $(head -c 200 "$tmp/out")"
}

for b in bench_slam bench_bow bench_fingerprint bench_text bench_robot bench_step; do
  expect_help "$b"
  expect_bad "$b" "--no-such-flag" --no-such-flag
done
expect_bad bench_slam "--probes = 'x'" --probes x 1000
expect_bad bench_slam "--probes: needs a value" --probes
expect_bad bench_slam "map size = '1'" 1
expect_bad bench_slam "top_k = 200000" --top-k 200000 1000
expect_bad bench_slam "/no/such/vocabulary" --vocabulary /no/such/vocabulary 1000
expect_bad bench_slam "/no/such/profile.yaml" --profile /no/such/profile.yaml 1000
expect_bad bench_bow "--s = 'x'" --s x
expect_bad bench_bow "map size = 'abc'" abc
expect_bad bench_bow "map size = ' 5'" " 5"
expect_bad bench_bow "map size = '+5'" +5
expect_bad bench_bow "--s = '0x1p1'" --s 0x1p1
expect_bad bench_bow "--s = 'inf'" --s inf
expect_bad bench_slam "--paged = '2000000'" --paged 2000000 1000
expect_bad bench_fingerprint "RUNS = '5'" 5
expect_bad bench_text "--split = 'x'" --classes --split x
expect_bad bench_text "--scales = 'x'" --classes --scales x
expect_bad bench_text "--signs = '0'" --signs 0
expect_bad bench_robot "no_such_world" no_such_world
expect_bad bench_step "STOPS = 'y'" x y

[ "$failed" = 0 ] && echo PASS
exit "$failed"
