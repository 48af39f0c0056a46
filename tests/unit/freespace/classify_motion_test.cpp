// The threshold (eq. 3) on constructed grids, eq. 4-5 on known free regions
// and the voting filter.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "freespace/classify.hpp"
#include "freespace/motion.hpp"

namespace percept::freespace {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST(Classify, ThresholdIsMeanPlusSampleDeviationWithinItsBounds) {
  // Values 1, 1, 1, 5: mean 2, sample deviation 2 -> threshold 4 (bounds 1.3 .. 1 + 6*0.5 = 4 hold it at 4).
  const std::vector<float> n{1, 1, 1, 5};
  ThresholdSettings s;
  s.floor_k = 0.6;
  s.ceiling_k = 6;
  const Classified c = classify(n, {0, 0, 0, 0}, 0.5, s);
  EXPECT_DOUBLE_EQ(c.mean, 2.0);
  EXPECT_DOUBLE_EQ(c.deviation, 2.0);
  EXPECT_DOUBLE_EQ(c.threshold, 4.0);
  EXPECT_EQ(c.cells, (std::vector<Cell>{Cell::kFree, Cell::kFree, Cell::kFree, Cell::kOccupied}));
}

TEST(Classify, ClearFloorIsNotCutThroughItsNoiseAndAFullFrameIsNotCalledFree) {
  ThresholdSettings s;  // floor 1 + 3 * spread, ceiling 1 + 6 * spread
  const std::vector<float> clear{0.9f, 1.0f, 1.1f, 1.05f, 0.95f};
  const Classified a = classify(clear, std::vector<float>(5, 0), 0.1, s);
  EXPECT_DOUBLE_EQ(a.threshold, 1.3);  // mean + deviation is below the floor
  for (Cell c : a.cells) EXPECT_EQ(c, Cell::kFree);
  const std::vector<float> busy{9, 9, 9, 9, 1.2f};
  const Classified b = classify(busy, std::vector<float>(5, 0), 0.1, s);
  EXPECT_DOUBLE_EQ(b.threshold, 1.6);  // held at the ceiling
  EXPECT_EQ(b.cells[0], Cell::kOccupied);
  EXPECT_EQ(b.cells[4], Cell::kFree);
}

TEST(Classify, OutliersMakeACellOccupiedAndNaNIsUnknown) {
  ThresholdSettings s;
  const Classified c = classify({1.0f, 1.0f, kNaN}, {0.0f, 0.02f, kNaN}, 0.1, s);
  EXPECT_EQ(c.cells, (std::vector<Cell>{Cell::kFree, Cell::kOccupied, Cell::kUnknown}));
}

std::vector<Cell> grid_of(const std::vector<std::string>& rows) {
  std::vector<Cell> out;
  for (const auto& r : rows) {
    for (char ch : r) out.push_back(ch == '1' ? Cell::kFree : ch == '0' ? Cell::kOccupied : Cell::kUnknown);
  }
  return out;
}

double column_heading(int c) { return 10.0 * (4 - c); }

TEST(Motion, AllFreeGoesStraightAtNearlyFullSpeed) {
  const auto cells = grid_of({"11111111", "11111111", "11111111"});
  const Motion m = motion_from_cells(cells, 3, 8, 50, column_heading);
  // Columns 3 and 4 are both 0.5 cells off centre; the first is taken.
  EXPECT_EQ(m.column, 3);
  EXPECT_EQ(m.free_rows, 3);
  EXPECT_DOUBLE_EQ(m.speed_cm_s, 50 - 50 * 0.5 / 4);  // eq. 5 with x = 0.5, max_x = 4
  EXPECT_DOUBLE_EQ(m.heading_deg, 10);
}

TEST(Motion, TallestFreeColumnWinsAndItsOffsetSlowsTheRobot) {
  const auto cells = grid_of({"10000000", "10000011", "10010011"});
  const Motion m = motion_from_cells(cells, 3, 8, 60, column_heading);
  EXPECT_EQ(m.column, 0);
  const double top = 60.0 * 3 / 3;                    // eq. 4
  EXPECT_DOUBLE_EQ(m.speed_cm_s, top - top * 3.5 / 4);  // eq. 5: x = -3.5
  EXPECT_DOUBLE_EQ(m.heading_deg, 40);
}

TEST(Motion, NothingFreeOnTheBottomRowStops) {
  const auto cells = grid_of({"11111111", "11111111", "00000000"});
  const Motion m = motion_from_cells(cells, 3, 8, 50, column_heading);
  EXPECT_EQ(m.column, -1);
  EXPECT_EQ(m.speed_cm_s, 0);
}

TEST(VotingFilter, OneNoisyFrameDoesNotStopTheRobotButAStopThatLastsDoes) {
  VotingFilter f({5, 15});
  const Motion go{40, 0, 3, 3}, stop{};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(f.push(go).speed_cm_s, 40);
  EXPECT_EQ(f.push(stop).speed_cm_s, 40);  // one frame of 5 votes to stop
  EXPECT_EQ(f.push(go).speed_cm_s, 40);
  EXPECT_EQ(f.push(stop).speed_cm_s, 40);  // 2 stop votes of 5
  EXPECT_EQ(f.push(stop).speed_cm_s, 0);   // 3 of 5: the robot stops
}

TEST(VotingFilter, AWindowOfOneFollowsEveryFrame) {
  VotingFilter f({1, 15});
  EXPECT_EQ(f.push({40, 0, 3, 3}).speed_cm_s, 40);
  EXPECT_EQ(f.push({}).speed_cm_s, 0);
}

}  // namespace
}  // namespace percept::freespace
