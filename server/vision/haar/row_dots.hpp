#pragma once
// Dot products of one vector with every row of a row-major matrix: the SVM
// stage's kernel, |x - sv|^2 from sv.x, for each of its hundreds of support
// vectors a window.
//
// With AVX2 and FMA (fma_enabled, cpu_features.hpp), four rows at a time
// in eight float lanes with fused multiply-adds, where Eigen's
// matrix-vector product in a baseline x86-64 build has SSE2 only: the
// robot and ball SVM kernels 1.4-1.5 times faster (svm_stage_bench); the
// goal's, 1.2 MB of support vectors, is bound by the cache's bandwidth
// and no faster. The sums are the same to float rounding, not to the bit (their
// order and the fused rounding differ): nothing downstream is compared bit
// for bit, unlike the cascade's feature values.

#include <cstddef>

namespace percept::vision {

// The row stride (in floats) row_dots wants: `columns` rounded up to 8.
// The padding must hold zeros, in the rows and in x.
constexpr std::size_t row_dot_stride(std::size_t columns) { return (columns + 7) / 8 * 8; }

// out[i] = sum_j rows[i * stride + j] * x[j], j < stride, for i < n.
// `stride`: row_dot_stride of the columns.
void row_dots(const float* rows, std::size_t n, std::size_t stride, const float* x, float* out);

}  // namespace percept::vision
