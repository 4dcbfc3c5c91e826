#pragma once
// The matcher's inner loops run over disparities and are written for the compiler to
// vectorise. The default x86-64 target has only SSE2 (no 32-bit integer min); GCC's
// target_clones adds an AVX2 copy of such a function, chosen once at load time by the CPU, so
// the build stays portable.

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define OSR_STEREO_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define OSR_STEREO_VECTOR_CLONES
#endif
