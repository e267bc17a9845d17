#!/usr/bin/env bash
# Sets everything up (see setup.sh), builds only the renderlab executable (not the tests) and
# runs it: the lab window on the default scene, or whatever the arguments say.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --app-only
exec build/bin/renderlab "$@"
