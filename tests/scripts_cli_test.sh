#!/bin/bash
# The scripts that install and build before they run check their arguments first: a bad
# argument is one line on stderr and exit 2, with nothing on stdout (scripts/setup, whose
# apt-get and build print there, is never reached). Usage: scripts_cli_test.sh SOURCE_DIR
set -u
src="$1"
failed=0
err="$(mktemp)" out="$(mktemp)" stubs="$(mktemp -d)"
trap 'rm -rf "$err" "$out" "$stubs"' EXIT
# Should a check let an argument through, what comes next fails at once instead of installing
# or building: the tools setup and the fuzz build call first are stubs that exit 97.
for tool in dpkg-query apt-get sudo cmake clang-14 clang++-14; do
  printf '#!/bin/sh\necho "%s reached: an argument check let a bad argument through" >&2\nexit 97\n' "$tool" >"$stubs/$tool"
  chmod +x "$stubs/$tool"
done
export PATH="$stubs:$PATH"
while IFS= read -r a; do
  # shellcheck disable=SC2086
  timeout 30 "$src/scripts/"$a >"$out" 2>"$err"
  rc=$?
  if [ "$rc" != 2 ]; then echo "FAIL: scripts/$a: exit $rc, not 2"; failed=1; fi
  if [ "$(wc -l <"$err")" != 1 ]; then echo "FAIL: scripts/$a: not one line on stderr: $(head -c 300 "$err")"; failed=1; fi
  if [ -s "$out" ]; then echo "FAIL: scripts/$a: printed on stdout (setup ran?): $(head -c 200 "$out")"; failed=1; fi
  echo "scripts/$a: $(cat "$err")"
done <<'LIST'
fuzz --no-such-flag
fuzz 0
fuzz 10 no_such_fuzzer
fit_weights --no-such-flag
train_cascades --no-such-flag
train_cascades no_such_detector
train_cascades --phase=bake
train_cascades --phase=
fuzz 99999999999999999999
ablation --no-such-flag
ablation no_such_scenario
LIST
[ "$failed" = 0 ] && echo PASS
exit "$failed"
