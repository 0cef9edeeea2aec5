// TORSION_VECTOR_VARIANTS before a hot function compiles it for AVX-512, AVX2 + FMA and the
// x86-64 baseline; the loader picks the best the machine has (GCC target_clones, an ifunc).
// Such files are built with -ffp-contract=off, so every variant rounds alike and results do
// not depend on the machine. A -march=native build (TORSION_NATIVE) has no need of variants.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(TORSION_NATIVE_BUILD)
#define TORSION_VECTOR_VARIANTS \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define TORSION_VECTOR_VARIANTS
#endif

// The loops a variant function calls must be compiled into each variant: inlined always.
#define TORSION_INLINE [[gnu::always_inline]] inline
