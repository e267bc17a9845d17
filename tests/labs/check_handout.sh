#!/usr/bin/env bash
# CI check of scripts/make-handout.sh: the students' hand-out ships no reference source, mutant
# or hidden test; it builds (the app too); its skeleton scores 0; and with the reference
# solutions pasted into its student.cpp files it scores every visible point.
#   check_handout.sh REPO WORKDIR
set -euo pipefail
repo=$1
work=$2
# ccache, when scripts/setup.sh found it: core's sources come from the cache the Release
# build filled (build/ccache, paths relative to the repository, so the same relative paths
# here hit it).
if command -v ccache >/dev/null && [[ -d $repo/build/ccache ]]; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CCACHE_DIR="$repo/build/ccache" CCACHE_BASEDIR="$repo"
fi
rm -rf "$work" && mkdir -p "$work"
"$repo/scripts/make-handout.sh" "$work/handout" >/dev/null
cd "$work/handout"
leaks=$(find . -name reference.cpp -o -name tests_hidden.cpp -o -type d -name mutants)
if [[ -n $leaks ]]; then echo "FAILED: the hand-out ships staff files: $leaks"; exit 1; fi
echo "the hand-out has no reference source, mutant or hidden test"

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j 2 >/dev/null
echo "the hand-out builds (renderlab and renderlab-grade)"

# "score: GOT/MAX (--impl student)" from the grader's last line.
score() { build/bin/renderlab grade --lab all --quiet | sed -n 's|^score: \([0-9.]*\)/\([0-9.]*\) .*|\1 \2|p'; }
read -r got max < <(score)
echo "skeleton: $got/$max"
if [[ $got != 0 || $max == 0 ]]; then echo "FAILED: the skeleton should score 0 of a nonzero maximum"; exit 1; fi

# Paste each lab's reference over its student.cpp, registered as the student's.
for lab in labs/[0-9][0-9]-*/; do
  perl -0pe 's/(RLAB_LAB_IMPLEMENTATION\([^;]*?)"reference"/$1"student"/s' "$repo/$lab/reference.cpp" > "$lab/student.cpp"
done
cmake --build build -j 2 >/dev/null
read -r got max2 < <(score)
echo "reference pasted into student.cpp: $got/$max2"
if [[ $got != "$max2" || $max2 != "$max" ]]; then echo "FAILED: the pasted reference should score $max/$max"; exit 1; fi
echo "3 passed, 0 failed"
