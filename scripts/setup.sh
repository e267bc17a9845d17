#!/usr/bin/env bash
# Shared set-up for scripts/run.sh and scripts/test.sh: installs missing Debian packages
# (as root or through sudo; otherwise prints the apt-get line and stops), configures and
# builds the Release preset (with --app-only just the renderlab executable; with --asan
# also the sanitizer preset). Idempotent: when nothing changed it only checks and returns.
set -euo pipefail
cd "$(dirname "$0")/.."

BUILD_PACKAGES=(cmake ninja-build g++ pkg-config libglm-dev libtinygltf-dev libtinyobjloader-dev
  libstb-dev libjpeg-dev doctest-dev nlohmann-json3-dev libglfw3-dev libimgui-dev libegl-dev libgl-dev
  libegl1-mesa-dev libgl1-mesa-dri)
TEST_PACKAGES=(xvfb xauth xdotool zip unzip ccache)

want=("${BUILD_PACKAGES[@]}")
asan=0
targets=()
for arg in "$@"; do
  case "$arg" in
    --test) want+=("${TEST_PACKAGES[@]}") ;;
    --asan) asan=1 ;;
    --app-only) targets=(--target renderlab) ;;
  esac
done

missing=()
for p in "${want[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [[ $(id -u) -eq 0 ]]; then SUDO=""; elif command -v sudo >/dev/null && sudo -n true 2>/dev/null; then SUDO="sudo"; else
    echo "renderlab: missing Debian packages. Install them with:" >&2
    echo "  sudo apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
  echo "renderlab: installing ${missing[*]}" >&2
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi

jobs=$(nproc)
# With ccache (a test package) the Release build fills build/ccache, paths relative to the
# repository; the hand-out and autograder checks (tests/labs/) build core's sources again in
# trees of their own and take them from there instead of compiling them twice more.
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_DIR="$PWD/build/ccache" CCACHE_BASEDIR="$PWD"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
[[ -f build/CMakeCache.txt ]] || cmake --preset release "${launcher[@]}" >/dev/null
cmake --build --preset release -j "$jobs" "${targets[@]}"
if ((asan)); then
  [[ -f build-asan/CMakeCache.txt ]] || cmake --preset asan "${launcher[@]}" >/dev/null
  cmake --build --preset asan -j "$jobs"
fi
