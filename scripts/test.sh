#!/usr/bin/env bash
# Sets everything up (see setup.sh), then runs the whole test suite through ctest, one ctest
# test per doctest case: the Release build (core, CLI, GPU and window tests) and the
# AddressSanitizer + UBSan build with every assert on (core suites). A case that cannot run
# here is reported as skipped, with its reason, never as passed.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --test --asan
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
for preset in release asan; do
  echo "== ctest --preset $preset"
  ctest --preset "$preset" -j 2 2>&1 | tee -a "$log" || status=1
  dir=build; [[ $preset == asan ]] && dir=build-asan
  # The reasons the skipped cases gave (rlab::test::skip prints "SKIPPED case: reason").
  grep -h '^SKIPPED ' "$dir/Testing/Temporary/LastTest.log" 2>/dev/null | sed "s/^/  $preset: /" || true
done
# ctest's own lines per build ("100% tests passed, 0 tests failed out of N") and the
# skipped tests with their reasons, then one line for both builds.
count() { grep -cE "^ *[0-9]+/[0-9]+ Test +#[0-9]+: .*[ *]($1) +[0-9.]+ sec\$" "$log" || true; }
passed=$(count 'Passed')
failed=$(count 'Failed|Exception|Timeout|Not Run|SEGFAULT|Subprocess aborted|Child aborted')
skipped=$(count 'Skipped')
echo "== both builds"
echo "tests: $passed passed, $failed failed, $skipped skipped"
exit $status
