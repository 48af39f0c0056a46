#pragma once
// The SVM stage's support vectors, kept for the dot products of one
// window's features with each of them (|x - sv|^2 from sv.x, hundreds of
// rows a window).
//
// Their values are rounded to half precision (IEEE binary16, to nearest,
// ties to even): the held-out figures of all three shipped models come out
// the same as with single precision, and where the processor has AVX2,
// FMA and F16C (fma_enabled, cpu_features.hpp) they are stored as halves,
// half the bytes to bring from memory once a frame (2.3 MB -> 1.2 MB for
// the three models), and summed four rows at a time in eight float lanes
// with fused multiply-adds. Elsewhere the same rounded values are kept as
// floats and Eigen's matrix-vector product sums them. The two give the
// same sums to float rounding, not to the bit (their order and the fused
// rounding differ): nothing downstream is compared bit for bit, unlike the
// cascade's feature values.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace percept::vision {

// `v` rounded to the nearest value of half precision (subnormals too).
// Throws std::invalid_argument beyond its range (|v| > 65504) or for NaN.
float round_to_half(float v);

class SupportRows {
 public:
  SupportRows() = default;
  // `values`: `n` rows of `columns` floats, row-major.
  SupportRows(const float* values, std::size_t n, std::size_t columns);
  std::size_t rows() const { return n_; }
  // The row length the dot products read: columns rounded up to 8, the
  // padding zero.
  std::size_t stride() const { return stride_; }
  // Row i's value j, as rounded.
  float at(std::size_t i, std::size_t j) const { return floats_.empty() ? half_to_float(i * stride_ + j) : floats_[i * stride_ + j]; }
  // out[i] = row i . x for every row; `x`: stride() floats, zero past the
  // columns.
  void dots(const float* x, float* out) const;
  // Whether the rows are stored as halves here.
  bool halves() const { return !halves_.empty(); }

 private:
  float half_to_float(std::size_t k) const;
  std::size_t n_ = 0, stride_ = 0;
  std::vector<float> floats_;          // the plain path
  std::vector<std::uint16_t> halves_;  // the AVX2 + FMA + F16C path
};

}  // namespace percept::vision
