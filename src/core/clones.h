/* VTG__CLONES: compile a hot loop twice, for AVX2 and for baseline x86-64, the variant chosen once at load time
 * (GCC target_clones, an ifunc). Only for loops whose result does not depend on the vector width: element-wise
 * passes, or sums whose lanes are written out in the code (src/track/point_sums.c). No fused multiply-adds
 * either way (-std=c11 implies -ffp-contract=off), so both variants give the same numbers
 * (docs/performance.md). Static functions only: GCC 12 exports the resolver of a cloned global function.
 */
#ifndef VTG_CORE_CLONES_H
#define VTG_CORE_CLONES_H

/* Not under GCC's ThreadSanitizer: the clones' ifunc resolvers are instrumented (__tsan_func_entry) and run while
 * the dynamic loader relocates libvtgear.so, before libtsan is initialised: the process segfaults before main
 * (docs/threading.md). */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__) && !defined(__SANITIZE_THREAD__)
#define VTG__CLONES __attribute__((target_clones("avx2", "default")))
#else
#define VTG__CLONES
#endif

/* 4 doubles per vector, loaded unaligned: running sums in 4 lanes written out in the code. In the AVX2 clone one
 * ymm register per vector, in the baseline clone two SSE2 halves: the same lane arithmetic, so the results do not
 * depend on the CPU. Macros, not functions: a 32-byte vector argument or return changes the ABI of the baseline
 * clone. */
typedef double vtg__v4d __attribute__((vector_size(32), aligned(8), may_alias));
#define VTG__LD4(p) (*(const vtg__v4d *)(p))
#define VTG__TOTAL4(a) (((a)[0] + (a)[2]) + ((a)[1] + (a)[3]))

#endif
