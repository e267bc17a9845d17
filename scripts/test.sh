#!/usr/bin/env bash
# Sets everything up (see setup.sh), then runs the whole test suite through ctest: the
# Release build (core, CLI, GPU and window tests) and the AddressSanitizer + UBSan build
# (core suites).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --test --asan
ctest --preset release -j 2
ctest --preset asan -j 2
