#!/usr/bin/env bash
# CI check of scripts/make-autograder.sh on a simulated Gradescope tree (AUTOGRADER_ROOT):
# setup.sh builds; an empty submission scores 0; the reference solutions as the submission
# score what renderlab-grade gives the reference (100 a lab, hidden tests included); a
# submission that does not compile scores 0 with the compiler's message.
#   check_autograder.sh REPO WORKDIR
set -euo pipefail
repo=$1
work=$2
# ccache, when scripts/setup.sh found it: core's sources come from the cache the Release
# build filled (build/ccache, paths relative to the repository, so the same relative paths
# here hit it).
if command -v ccache >/dev/null && [[ -d $repo/build/ccache ]]; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CCACHE_DIR="$repo/build/ccache" CCACHE_BASEDIR="$repo"
fi
rm -rf "$work" && mkdir -p "$work/autograder"
export AUTOGRADER_ROOT="$work/autograder"
"$repo/scripts/make-autograder.sh" "$work/autograder.zip" >/dev/null
unzip -q "$work/autograder.zip" -d "$AUTOGRADER_ROOT/source-zip"
mv "$AUTOGRADER_ROOT/source-zip/source" "$AUTOGRADER_ROOT/source"
bash "$AUTOGRADER_ROOT/source-zip/setup.sh" >/dev/null
echo "setup.sh builds renderlab-grade"

# The top-level score: the first "score" key (nlohmann writes the keys sorted, "tests" last).
top_score() { grep -o '"score": *[0-9.]*' "$AUTOGRADER_ROOT/results/results.json" | head -n 1 | sed 's/.*: *//'; }
submit() {  # submit NAME: runs run_autograder on $AUTOGRADER_ROOT/submission
  bash "$AUTOGRADER_ROOT/source-zip/run_autograder" > "$work/$1.log" 2>&1
}
mkdir -p "$AUTOGRADER_ROOT/submission"
submit empty
empty=$(top_score)
echo "empty submission: $empty"
[[ $empty == 0 || $empty == 0.0 ]] || { echo "FAILED: an empty submission should score 0"; exit 1; }

nlabs=0
for lab in "$repo"/labs/[0-9][0-9]-*/; do
  name=$(basename "$lab")
  mkdir -p "$AUTOGRADER_ROOT/submission/$name"
  perl -0pe 's/(RLAB_LAB_IMPLEMENTATION\([^;]*?)"reference"/$1"student"/s' "$lab/reference.cpp" \
    > "$AUTOGRADER_ROOT/submission/$name/student.cpp"
  nlabs=$((nlabs + 1))
done
submit reference
full=$(top_score)
echo "the reference as the submission: $full (labs: $nlabs)"
[[ ${full%.0} == $((100 * nlabs)) ]] || { echo "FAILED: expected $((100 * nlabs))"; cat "$work/reference.log"; exit 1; }

first=$(ls -d "$AUTOGRADER_ROOT"/submission/*/ | head -n 1)
echo "this is not C++" > "$first/student.cpp"
submit broken
broken=$(top_score)
echo "a submission that does not compile: $broken"
grep -q "does not compile" "$AUTOGRADER_ROOT/results/results.json" || { echo "FAILED: no compiler message"; exit 1; }
[[ $broken == 0 || $broken == 0.0 ]] || { echo "FAILED: a broken submission should score 0"; exit 1; }
echo "3 passed, 0 failed"
