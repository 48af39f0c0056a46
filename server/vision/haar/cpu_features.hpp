#pragma once
// Which vector paths the vision code may take. The AVX2 paths (the
// cascade's lockstep windows, the integral tables, the colour planes) run
// where the processor has AVX2, unless the environment variable
// PERCEPT_NO_AVX2 is set (to any value): then the plain paths run, which
// give the same results, so the two can be compared on one machine (the
// unit tests run the vision tests both ways).

// Where the compiler can put AVX2 code into a build for the baseline
// processor (GCC or clang on x86), PERCEPT_AVX2_CODE is defined and
// PERCEPT_AVX2 marks a function compiled for AVX2, to be called only where
// avx2_enabled(). (Helpers need the mark too: a lambda inside such a
// function does not inherit it.)
#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
#define PERCEPT_AVX2_CODE 1
#define PERCEPT_AVX2 __attribute__((target("avx2")))
// For AVX2 code with fused multiply-adds and half-precision conversions,
// called only where fma_enabled().
#define PERCEPT_AVX2_FMA __attribute__((target("avx2,fma,f16c")))
#endif

namespace percept::vision {

bool avx2_enabled();  // read once, on first use
// AVX2, FMA and F16C (never without avx2_enabled()). Only paths that may
// round otherwise than their plain twin take it: the SVM stage's kernel
// (support_rows.hpp).
bool fma_enabled();
// Whether the processor converts half precision (F16C), whatever the
// environment says.
bool f16c_supported();

}  // namespace percept::vision
