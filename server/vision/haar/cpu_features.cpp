#include "vision/haar/cpu_features.hpp"

#include <cstdlib>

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

bool fma_enabled() {
  static const bool enabled = [] {
#ifdef PERCEPT_AVX2_CODE
    return avx2_enabled() && __builtin_cpu_supports("fma") != 0 && __builtin_cpu_supports("f16c") != 0;
#else
    return false;
#endif
  }();
  return enabled;
}

}  // namespace percept::vision
