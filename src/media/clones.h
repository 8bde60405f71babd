/* clones.h - KICK_CLONES: a function compiled three times, for AVX-512
 * (x86-64-v4), for AVX2 and for the x86-64 baseline (SSE2), the loader
 * choosing by the processor (GCC's and clang's target_clones, an ifunc).
 * For the plain byte loops of the frame writers, which the compiler
 * vectorises: AVX2 does them in half the time of SSE2, and AVX-512 the
 * yuv420p conversion of an RGBA frame in 0.78 against 1.37 ms (bench_video
 * part C). Elsewhere it is nothing. */
#ifndef KICK_MEDIA_CLONES_H
#define KICK_MEDIA_CLONES_H

#if defined(__x86_64__) && defined(__ELF__) && (defined(__GNUC__) || defined(__clang__))
#define KICK_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define KICK_CLONES
#endif

#endif
