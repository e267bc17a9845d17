#!/usr/bin/env bash
# Sets everything up (see setup.sh), builds the executable and grades the labs:
#   scripts/grade.sh                  every lab, your student.cpp files, the visible tests
#   scripts/grade.sh --lab 01         one lab (any option of `renderlab grade`)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --app-only >&2
exec build/bin/renderlab grade "$@"
