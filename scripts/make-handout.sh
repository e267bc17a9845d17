#!/usr/bin/env bash
# Writes the students' hand-out into DIR (which must not exist or be empty):
#   scripts/make-handout.sh DIR
# It is this tree (the files git tracks or would track) without what stays with the staff:
# no lab's reference.cpp (compiled instead into labs/prebuilt/librlab_lab_reference.a, as
# draw-svg ships its reference renderer), no mutants/, no tests_hidden.cpp, no tests/ (the
# project's own suites), no .ci/ and no make-*.sh. Its README.md is the students' (two
# commands on a fresh Debian 12); this tree's README becomes README-renderlab.md.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: scripts/make-handout.sh DIR}
if [[ -e $out && -n $(ls -A "$out" 2>/dev/null) ]]; then
  echo "make-handout: $out exists and is not empty" >&2
  exit 2
fi

# The reference archive, built from this tree's sources with the Release preset.
scripts/setup.sh --app-only >/dev/null
cmake --build --preset release --target rlab_lab_reference >/dev/null

# Copy the tree, then take out what stays with the staff.
mkdir -p "$out"
git ls-files -co --exclude-standard -z | tar --null -T - -cf - | tar -xf - -C "$out"
rm -rf "$out"/labs/*/reference.cpp "$out"/labs/*/mutants "$out"/labs/*/tests_hidden.cpp \
       "$out"/tests "$out"/.ci "$out"/scripts/make-handout.sh "$out"/scripts/make-autograder.sh \
       "$out"/scripts/test.sh \
       "$out"/build "$out"/build-asan
mkdir -p "$out/labs/prebuilt"
cp build/labs/librlab_lab_reference.a "$out/labs/prebuilt/"
mv "$out/README.md" "$out/README-renderlab.md"

labs=$(cd labs && ls -d [0-9][0-9]-* | sed 's|^|  labs/|')
cat > "$out/README.md" <<EOT
# renderlab — the lab hand-out

Your labs are in labs/, one folder each; each folder's README.md is the exercise. You write
the functions marked TODO in its student.cpp.

$labs

## Two commands (Debian 12)

\`\`\`sh
scripts/run.sh --lab 01      # set up, build, open the app: view A your code, view B the reference, |A - B|
scripts/grade.sh --lab 01    # build and grade your student.cpp against the visible tests
\`\`\`

Both install the missing Debian packages when run as root or with sudo (otherwise they print
the \`apt-get install\` line), build into build/, and are quick when nothing changed. Without a
display, \`build/bin/renderlab render --lab 01 --out out\` writes your picture to out/color.png.

The reference solutions come compiled (labs/prebuilt/). Hidden tests run when your work is
graded. README-renderlab.md describes the whole tool; docs/ has a page per algorithm.
EOT
echo "$out"
