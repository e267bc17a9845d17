#!/usr/bin/env bash
# Writes a Gradescope autograder for the labs into FILE.zip:
#   scripts/make-autograder.sh FILE.zip
# The zip holds setup.sh and run_autograder (Gradescope's names) and source/, this whole tree
# (staff side: references, mutants, hidden tests). On Gradescope's Debian/Ubuntu image:
#   setup.sh        installs the packages and builds renderlab-grade (no window, no GPU)
#   run_autograder  copies every labs/NN-name/student.cpp found in the submission over the
#                   skeleton (a lab without one keeps the skeleton and scores 0), builds, and
#                   writes /autograder/results/results.json with all tests (hidden ones are
#                   shown after the grades are published). A submission that does not compile
#                   scores 0 with the compiler's message.
# AUTOGRADER_ROOT (default /autograder) lets CI run both on a simulated tree.
set -euo pipefail
cd "$(dirname "$0")/.."
zip_path=${1:?usage: scripts/make-autograder.sh FILE.zip}
command -v zip >/dev/null || { echo "make-autograder: needs zip (apt-get install zip)" >&2; exit 1; }
zip_path=$(realpath -m "$zip_path")
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
mkdir -p "$stage/source"
git ls-files -co --exclude-standard -z | tar --null -T - -cf - | tar -xf - -C "$stage/source"

cat > "$stage/setup.sh" <<'EOT'
#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder's image.
set -euo pipefail
root=${AUTOGRADER_ROOT:-/autograder}
cd "$root/source"
packages=(cmake ninja-build g++ pkg-config libglm-dev libtinygltf-dev libtinyobjloader-dev libstb-dev libjpeg-dev
          doctest-dev nlohmann-json3-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
fi
cmake -S . -B build-grade -G Ninja -DCMAKE_BUILD_TYPE=Release -DRLAB_BUILD_APP=OFF -DRLAB_BUILD_TESTS=OFF >/dev/null
cmake --build build-grade --target renderlab-grade
EOT

cat > "$stage/run_autograder" <<'EOT'
#!/usr/bin/env bash
# Gradescope runs this for every submission: the student's files in $root/submission.
set -uo pipefail
root=${AUTOGRADER_ROOT:-/autograder}
src="$root/source"
mkdir -p "$root/results"
# Put each lab's student.cpp from the submission (at any depth: labs/NN-name/student.cpp or
# NN-name/student.cpp) over the skeleton; report what was found.
report=""
for lab in "$src"/labs/[0-9][0-9]-*/; do
  name=$(basename "$lab")
  skeleton="$lab/student.cpp.skeleton"
  [[ -f $skeleton ]] || cp "$lab/student.cpp" "$skeleton"
  file=$(find "$root/submission" -path "*$name/student.cpp" -print -quit 2>/dev/null)
  if [[ -n $file ]]; then
    cp "$file" "$lab/student.cpp"
    report+="$name: graded ${file#"$root/submission/"}"$'\n'
  else
    cp "$skeleton" "$lab/student.cpp"
    report+="$name: no $name/student.cpp in the submission: the skeleton is graded"$'\n'
  fi
done
if ! build_log=$(cmake --build "$src/build-grade" --target renderlab-grade 2>&1); then
  message=$(printf '%s\n\nThe submission does not compile:\n%s\n' "$report" "$(echo "$build_log" | grep -v '^\[' | tail -n 60)")
  # JSON string escaping in bash: backslash, quote, control characters.
  escaped=$(printf '%s' "$message" | sed -e 's/\\/\\\\/g' -e 's/"/\\"/g' -e 's/\t/\\t/g' | sed -e ':a;N;$!ba;s/\n/\\n/g' | tr -d '\r')
  printf '{"score": 0, "output": "%s", "stdout_visibility": "visible", "tests": []}\n' "$escaped" \
    > "$root/results/results.json"
  echo "$message"
  exit 0
fi
echo "$report"
"$src/build-grade/bin/renderlab-grade" --lab all --tests all --out "$root/results/results.json"
EOT
chmod +x "$stage/setup.sh" "$stage/run_autograder"
rm -f "$zip_path"
(cd "$stage" && zip -qr "$zip_path" setup.sh run_autograder source)
echo "$zip_path"
