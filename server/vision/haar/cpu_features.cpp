#include "vision/haar/cpu_features.hpp"

#include <cstdlib>

#ifdef PERCEPT_AVX2_CODE
#include <cpuid.h>
#endif

namespace percept::vision {

bool avx2_enabled() {
  static const bool enabled = [] {
    if (std::getenv("PERCEPT_NO_AVX2") != nullptr) return false;
#ifdef PERCEPT_AVX2_CODE
    return __builtin_cpu_supports("avx2") != 0;
#else
    return false;
#endif
  }();
  return enabled;
}

bool f16c_supported() {
#ifdef PERCEPT_AVX2_CODE
  // CPUID leaf 1, ECX bit 29 (clang's __builtin_cpu_supports has no "f16c").
  unsigned a = 0, b = 0, c = 0, d = 0;
  return __get_cpuid(1, &a, &b, &c, &d) != 0 && (c & bit_F16C) != 0;
#else
  return false;
#endif
}

bool fma_enabled() {
  static const bool enabled = [] {
#ifdef PERCEPT_AVX2_CODE
    return avx2_enabled() && __builtin_cpu_supports("fma") != 0 && f16c_supported();
#else
    return false;
#endif
  }();
  return enabled;
}

}  // namespace percept::vision
