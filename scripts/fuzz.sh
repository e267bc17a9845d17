#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/, Debian's clang 14 with ASan + UBSan) in build-fuzz/
# and fuzzes one target, or every target in turn, for SECONDS each (default 60), one job.
#
#   scripts/fuzz.sh                 # every target, 60 s each
#   scripts/fuzz.sh gltf 600        # one target
#   FUZZ_ARGS="-runs=1000000" scripts/fuzz.sh obj   # extra libFuzzer flags
#
# Seeds: fuzz/corpus/TARGET (committed, read only). New inputs: build-fuzz/corpus/TARGET.
# Findings: build-fuzz/artifacts/TARGET/crash-* (oom-*, timeout-*, leak-*); reproduce one
# with build-fuzz/bin/fuzz_TARGET FILE, then commit it under tests/data/fuzz/TARGET/ with
# the fix (ctest replays that folder in the default build).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
targets=(obj gltf glb image camera cli panorama trace)
target="${1:-all}"
seconds="${2:-60}"
if [[ "$target" != all && ! " ${targets[*]} " =~ " $target " ]]; then
  echo "fuzz.sh: unknown target '$target' (one of: ${targets[*]}, all)" >&2
  exit 2
fi
[[ "$target" == all ]] && run=("${targets[@]}") || run=("$target")

build="$root/build-fuzz"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DRLAB_FUZZ=ON -DRLAB_SANITIZE=ON -DRLAB_SIMD_CLONES=OFF -DRLAB_BUILD_APP=OFF -DRLAB_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j2 --target "${run[@]/#/fuzz_}"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export OMP_NUM_THREADS=1
for t in "${run[@]}"; do
  mkdir -p "$build/corpus/$t" "$build/artifacts/$t" "$build/run/$t"
  dict=()
  [[ -f "$root/fuzz/dict/$t.dict" ]] && dict=(-dict="$root/fuzz/dict/$t.dict")
  # Images: a 4 KB PNG or JPEG can honestly declare millions of pixels, and decoding them
  # took the rate from ~10k to ~500 executions a second; 1 KB inputs keep the fuzzer on the
  # headers and chunk structure (FUZZ_ARGS="-max_len=N" overrides it: the last flag wins).
  len=()
  [[ "$t" == image || "$t" == panorama ]] && len=(-max_len=1024)
  echo "== fuzz_$t: ${seconds} s"
  # An empty working folder: relative resources the inputs name (MTL files, buffers,
  # textures) are looked up there and never found.
  (cd "$build/run/$t" && "$build/bin/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
     -print_final_stats=1 "${dict[@]}" "${len[@]}" -artifact_prefix="$build/artifacts/$t/" \
     ${FUZZ_ARGS:-} "$build/corpus/$t" "$root/fuzz/corpus/$t") || echo "== fuzz_$t: finding (see above and $build/artifacts/$t/)"
done
