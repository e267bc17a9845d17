// Runtime ISA dispatch for the vectorised loops (GCC function multiversioning,
// target_clones): the function is compiled twice, for AVX2 (8 floats an instruction) and for
// the x86-64 baseline (SSE2, 4), and the dynamic loader picks the clone the CPU runs (an
// ifunc), so the binary stays portable (docs/architecture.md: no -march=native). flatten inlines the
// helpers of the same file into each clone, compiled for that clone's ISA; calls into other
// files and libm (sample_texture_batch, powf, exp2f) stay baseline code. Both clones
// compute the same bits:
// core is built with -ffp-contract=off (no FMA), and SIMD add, mul, div and sqrt are
// correctly rounded at any width.
//
// RLAB_SIMD_CLONES=OFF (the sanitizer build) compiles the baseline clone alone, which the
// tests then exercise on an AVX2 machine too.
#pragma once

#if defined(RLAB_SIMD_CLONES) && defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define RLAB_VECTORISED [[gnu::target_clones("avx2", "default"), gnu::flatten]]
#else
#define RLAB_VECTORISED [[gnu::flatten]]
#endif

// The same with an AVX-512 clone too (x86-64-v4: 16 floats or 8 doubles an instruction, and 32
// vector registers, which scalar double code with many live values also gains from).
#if defined(RLAB_SIMD_CLONES) && defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define RLAB_VECTORISED_WIDE [[gnu::target_clones("arch=x86-64-v4", "avx2", "default"), gnu::flatten]]
#else
#define RLAB_VECTORISED_WIDE RLAB_VECTORISED
#endif

// Whether the AVX2 clones run (the CPU has AVX2 and the clones are compiled in); for code that
// picks an explicit AVX2 kernel the same way, and for the benches' kernel names.
inline bool simd_avx2_active() {
#if defined(RLAB_SIMD_CLONES) && defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}
