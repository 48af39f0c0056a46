// SupportRows: half-precision rounding against known values, and the dot
// products against sums in double of the rounded rows, on shapes that
// leave remainders (rows not a multiple of four, columns not of eight).
// VisionWithoutAvx2 runs it again on the plain path.
#include "vision/haar/support_rows.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace percept::vision {
namespace {

TEST(SupportRows, RoundToHalfKeepsElevenSignificantBitsTiesToEven) {
  EXPECT_EQ(round_to_half(1.0f), 1.0f);
  EXPECT_EQ(round_to_half(0.0f), 0.0f);
  EXPECT_EQ(round_to_half(1.0f + std::ldexp(1.0f, -11)), 1.0f) << "a tie, to the even neighbour";
  EXPECT_EQ(round_to_half(1.0f + 3 * std::ldexp(1.0f, -11)), 1.0f + std::ldexp(1.0f, -9)) << "a tie, to the even neighbour";
  EXPECT_EQ(round_to_half(1.0f + std::ldexp(1.0f, -10)), 1.0f + std::ldexp(1.0f, -10)) << "one step above 1";
  EXPECT_EQ(round_to_half(0.1f), 0.0999755859375f);
  EXPECT_EQ(round_to_half(-0.1f), -0.0999755859375f);
  EXPECT_EQ(round_to_half(std::ldexp(1.0f, -20)), std::ldexp(1.0f, -20)) << "a subnormal half";
  EXPECT_EQ(round_to_half(std::ldexp(3.0f, -26)), std::ldexp(1.0f, -24)) << "under the smallest step";
  EXPECT_EQ(round_to_half(65504.0f), 65504.0f);
  EXPECT_THROW(round_to_half(65505.0f), std::invalid_argument);
  EXPECT_THROW(round_to_half(std::numeric_limits<float>::quiet_NaN()), std::invalid_argument);
}

TEST(SupportRows, DotsMatchSumsInDoubleOfTheRoundedRows) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> value(-1.0f, 1.0f);
  for (const std::size_t rows : {1u, 3u, 4u, 13u, 545u}) {
    for (const std::size_t columns : {5u, 8u, 348u}) {
      std::vector<float> m(rows * columns);
      for (float& v : m) v = value(rng);
      const SupportRows sr(m.data(), rows, columns);
      ASSERT_EQ(sr.rows(), rows);
      ASSERT_EQ(sr.stride(), (columns + 7) / 8 * 8);
      std::vector<float> x(sr.stride(), 0.0f), out(rows, 0.0f);
      for (std::size_t j = 0; j < columns; ++j) x[j] = value(rng);
      sr.dots(x.data(), out.data());
      for (std::size_t i = 0; i < rows; ++i) {
        double want = 0, scale = 0;
        for (std::size_t j = 0; j < columns; ++j) {
          const float v = sr.at(i, j);
          ASSERT_EQ(v, round_to_half(m[i * columns + j]));
          want += static_cast<double>(v) * x[j];
          scale += std::abs(static_cast<double>(v) * x[j]);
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
