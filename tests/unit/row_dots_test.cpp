// row_dots against sums in double, on shapes that leave remainders (rows
// not a multiple of four, columns not of eight). VisionWithoutAvx2 runs it
// again on the plain path.
#include "vision/haar/row_dots.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace percept::vision {
namespace {

TEST(RowDots, StrideRoundsColumnsUpToEight) {
  EXPECT_EQ(row_dot_stride(1), 8u);
  EXPECT_EQ(row_dot_stride(8), 8u);
  EXPECT_EQ(row_dot_stride(196), 200u);
  EXPECT_EQ(row_dot_stride(348), 352u);
}

TEST(RowDots, MatchSumsInDoubleOnEveryRow) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> value(-1.0f, 1.0f);
  for (const std::size_t rows : {1u, 3u, 4u, 13u, 545u}) {
    for (const std::size_t columns : {5u, 8u, 348u}) {
      const std::size_t stride = row_dot_stride(columns);
      std::vector<float> m(rows * stride, 0.0f), x(stride, 0.0f), out(rows, 0.0f);
      for (std::size_t i = 0; i < rows; ++i) {
        for (std::size_t j = 0; j < columns; ++j) m[i * stride + j] = value(rng);
      }
      for (std::size_t j = 0; j < columns; ++j) x[j] = value(rng);
      row_dots(m.data(), rows, stride, x.data(), out.data());
      for (std::size_t i = 0; i < rows; ++i) {
        double want = 0, scale = 0;
        for (std::size_t j = 0; j < columns; ++j) {
          want += static_cast<double>(m[i * stride + j]) * x[j];
          scale += std::abs(static_cast<double>(m[i * stride + j]) * x[j]);
        }
        // Float rounding of a sum of `columns` terms, whatever their order.
        EXPECT_NEAR(out[i], want, 1e-6 * static_cast<double>(columns) * scale + 1e-30)
            << rows << " rows, " << columns << " columns, row " << i;
      }
    }
  }
}

}  // namespace
}  // namespace percept::vision
