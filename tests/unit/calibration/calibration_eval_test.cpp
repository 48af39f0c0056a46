// Tables 1-3 from placements whose answer is known: the head model's own
// placements, scored with the truth shifted by a known amount.
#include <gtest/gtest.h>

#include "eval_tool/calibration_eval.hpp"
#include "synthetic_placements.hpp"

namespace percept::eval {
namespace {

TEST(CalibrationEval, TablesOneToThreeOfAKnownError) {
  auto map = calibration::testing::synthetic_map({-8, 0, 8}, {30, 40, 50}, {20, 35});
  for (auto& p : map) {
    if (p.seen.tilt_deg == 35) p.truth.bearing_deg -= 1.0;  // at 35 the method reads 1 deg too far left
  }
  const calibration::Calibrator c(calibration::GeometricModel({}, {}), std::nullopt);
  const MethodSpec geometric{"geometric", calibration::Method::kGeometric, false};
  const AngleTables t = angle_tables(map, c, geometric, "ball");
  ASSERT_EQ(t.cells.size(), 2u);
  EXPECT_EQ(t.placed, map.size());
  EXPECT_NEAR(t.tilt_mean_deviation_deg.at(20), 0, 0.02);
  EXPECT_NEAR(t.tilt_mean_deviation_deg.at(35), 1, 0.02);
  EXPECT_NEAR(t.mean_table3_deg, 0.5, 0.02);
  EXPECT_NEAR(t.worst_abs_error_deg, 1, 0.02);
  const AngleCell& cell = t.cells.at(35).at(-9.0);
  EXPECT_NEAR(cell.mean_deg, -8, 0.02) << "Table 1: the angle got";
  EXPECT_NEAR(cell.deviation_deg, 1, 0.02) << "Table 2";
  for (auto& p : map) p.truth.range_cm *= 1.1;
  const DistanceScore d = distance_score(map, c, geometric, "ball");
  EXPECT_NEAR(d.mean_rel_error, 0.1 / 1.1, 0.002);
}

}  // namespace
}  // namespace percept::eval
