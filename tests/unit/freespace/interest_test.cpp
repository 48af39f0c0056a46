// Eq. 6 on constructed grids.
#include <limits>

#include <gtest/gtest.h>

#include "freespace/interest.hpp"

namespace percept::freespace {
namespace {

TEST(InterestOperator, PeaksOnTheOneCellUnlikeItsNeighbours) {
  std::vector<float> n(5 * 6, 1.0f);
  n[2 * 6 + 3] = 4.0f;  // a ball
  const auto r = interest_responses(n, 5, 6);
  EXPECT_DOUBLE_EQ(r[2 * 6 + 3], 8 * 4.0 - 8 * 1.0);
  EXPECT_DOUBLE_EQ(r[2 * 6 + 2], 8 * 1.0 - 7 * 1.0 - 4.0);  // beside it: negative
  EXPECT_DOUBLE_EQ(r[0], 0);                                // clear floor: nothing
  const auto p = interest_peak(n, 5, 6, 5.0);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->cell, 2 * 6 + 3);
}

TEST(InterestOperator, AWideRegionDoesNotPeakInsideAndNothingWeakIsAPeak) {
  std::vector<float> n(5 * 6, 1.0f);
  for (int c = 0; c < 6; ++c) n[static_cast<std::size_t>(c)] = n[static_cast<std::size_t>(6 + c)] = 3.0f;  // a wall along the top
  const auto r = interest_responses(n, 5, 6);
  EXPECT_DOUBLE_EQ(r[2], 0);  // inside the wall (the border repeats)
  EXPECT_FALSE(interest_peak(std::vector<float>(30, 1.0f), 5, 6, 1.0));
  std::vector<float> unknown(30, std::numeric_limits<float>::quiet_NaN());
  EXPECT_FALSE(interest_peak(unknown, 5, 6, -100));
}

}  // namespace
}  // namespace percept::freespace
