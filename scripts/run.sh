#!/usr/bin/env bash
# Sets everything up (see setup.sh) and runs renderlab on the default scene.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
exec build/bin/renderlab "$@"
