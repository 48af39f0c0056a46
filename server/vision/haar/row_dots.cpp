#include "vision/haar/row_dots.hpp"

#include <Eigen/Core>

#include "vision/haar/cpu_features.hpp"

#ifdef PERCEPT_AVX2_CODE
#include <immintrin.h>
#endif

namespace percept::vision {
namespace {

// By Eigen, whose matrix-vector product vectorises for the build's baseline.
void row_dots_plain(const float* rows, std::size_t n, std::size_t stride, const float* x, float* out) {
  using Rows = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const auto ni = static_cast<Eigen::Index>(n), si = static_cast<Eigen::Index>(stride);
  Eigen::Map<Eigen::VectorXf>(out, ni).noalias() = Eigen::Map<const Rows>(rows, ni, si) * Eigen::Map<const Eigen::VectorXf>(x, si);
}

#ifdef PERCEPT_AVX2_CODE

PERCEPT_AVX2_FMA inline float lane_sum(__m256 v) {
  const __m128 four = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
  const __m128 two = _mm_add_ps(four, _mm_movehl_ps(four, four));
  return _mm_cvtss_f32(_mm_add_ss(two, _mm_movehdup_ps(two)));
}

// Four rows share each load of x; their four sums are independent chains.
PERCEPT_AVX2_FMA void row_dots_fma(const float* rows, std::size_t n, std::size_t stride, const float* x, float* out) {
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const float* r = rows + i * stride;
    __m256 s0 = _mm256_setzero_ps(), s1 = s0, s2 = s0, s3 = s0;
    for (std::size_t j = 0; j < stride; j += 8) {
      const __m256 v = _mm256_loadu_ps(x + j);
      s0 = _mm256_fmadd_ps(_mm256_loadu_ps(r + j), v, s0);
      s1 = _mm256_fmadd_ps(_mm256_loadu_ps(r + stride + j), v, s1);
      s2 = _mm256_fmadd_ps(_mm256_loadu_ps(r + 2 * stride + j), v, s2);
      s3 = _mm256_fmadd_ps(_mm256_loadu_ps(r + 3 * stride + j), v, s3);
    }
    out[i] = lane_sum(s0);
    out[i + 1] = lane_sum(s1);
    out[i + 2] = lane_sum(s2);
    out[i + 3] = lane_sum(s3);
  }
  for (; i < n; ++i) {
    const float* r = rows + i * stride;
    __m256 s = _mm256_setzero_ps();
    for (std::size_t j = 0; j < stride; j += 8) s = _mm256_fmadd_ps(_mm256_loadu_ps(r + j), _mm256_loadu_ps(x + j), s);
    out[i] = lane_sum(s);
  }
}

#endif

}  // namespace

void row_dots(const float* rows, std::size_t n, std::size_t stride, const float* x, float* out) {
#ifdef PERCEPT_AVX2_CODE
  if (fma_enabled()) {
    row_dots_fma(rows, n, stride, x, out);
    return;
  }
#endif
  row_dots_plain(rows, n, stride, x, out);
}

}  // namespace percept::vision
