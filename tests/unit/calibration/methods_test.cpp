// The three calibration methods on placements made with the head model:
// the geometric one places them exactly; when the truth differs from the
// head model by a smooth error, the hybrid learns it and the geometric model
// keeps it; other classes, and a missing model, fall back to geometry.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "calibration/calibrator.hpp"
#include "calibration/train.hpp"
#include "synthetic_placements.hpp"

namespace percept::calibration {
namespace {

using testing::synthetic_map;
using testing::synthetic_placement;

TEST(GeometricModel, PlacesAFloorPointItsBoxStandsOn) {
  const GeometricModel g({}, {});
  for (double tilt : {20.0, 50.0}) {
    const auto p = synthetic_placement(-10, 45, tilt);
    ASSERT_TRUE(p);
    const auto got = g.locate(p->seen);
    ASSERT_TRUE(got);
    EXPECT_NEAR(got->bearing_deg, -10, 0.01);
    EXPECT_NEAR(got->range_cm, 45, 0.05);
  }
  Observation sky;
  sky.box = {300, 0, 10, 10};  // above the horizon at no tilt
  EXPECT_FALSE(g.locate(sky));
}

// The truth the robot would measure if its head model were 0.6 deg and 3 %
// off, smoothly over the image.
std::vector<Placement> skewed(std::vector<Placement> map) {
  for (auto& p : map) {
    p.truth.bearing_deg += 0.6 + 0.01 * p.truth.bearing_deg;
    p.truth.range_cm *= 1.03;
  }
  return map;
}

SvrGrid small_grid() {
  SvrGrid g;
  g.c = {10, 100};
  g.gamma = {0.3, 1};
  g.folds = 3;
  return g;
}

TEST(Calibrator, TheHybridLearnsTheHeadModelsErrorAndTheSvrTheWholeMap) {
  std::vector<double> angles, dists;
  for (double a = -20; a <= 20; a += 4) angles.push_back(a);
  for (double d = 25; d <= 90; d += 5) dists.push_back(d);
  const auto train = skewed(synthetic_map(angles, dists, {35}));
  ASSERT_GT(train.size(), 100u);
  const GeometricModel g({}, {});
  TrainReport report;
  const Calibrator c(g, train_model(train, g, "ball", small_grid(), 3, &report));
  EXPECT_EQ(report.placements, train.size());
  EXPECT_EQ(report.off_floor, 0u);
  // Between the training placements.
  const auto held_out = skewed(synthetic_map({-14, -2, 6, 18}, {32, 47, 66, 83}, {35}));
  ASSERT_GT(held_out.size(), 10u);
  for (const auto& p : held_out) {
    const auto hybrid = c.locate(Method::kHybrid, p.seen, "ball");
    const auto geometric = c.locate(Method::kGeometric, p.seen, "ball");
    const auto svr = c.locate(Method::kSvr, p.seen, "ball");
    ASSERT_TRUE(hybrid && geometric && svr);
    EXPECT_NEAR(hybrid->bearing_deg, p.truth.bearing_deg, 0.1);
    EXPECT_NEAR(hybrid->range_cm, p.truth.range_cm, 0.01 * p.truth.range_cm);
    EXPECT_GT(std::abs(geometric->bearing_deg - p.truth.bearing_deg), 0.4) << "the head model keeps its error";
    EXPECT_NEAR(svr->bearing_deg, p.truth.bearing_deg, 0.3);
    EXPECT_NEAR(svr->range_cm, p.truth.range_cm, 0.05 * p.truth.range_cm) << "from the box height alone";
    // A robot is not what the model learned: the head model places it.
    const auto robot = c.locate(Method::kHybrid, p.seen, "robot");
    ASSERT_TRUE(robot);
    EXPECT_DOUBLE_EQ(robot->bearing_deg, geometric->bearing_deg);
  }
}

TEST(Calibrator, PanTurnsTheSvrsAngleAndBiasCorrectionAddsTheMeanError) {
  const auto train = synthetic_map({-16, -8, 0, 8, 16}, {30, 40, 50, 60}, {35});
  const GeometricModel g({}, {});
  CalibrationModel m = train_model(train, g, "ball", small_grid(), 1);
  m.angle_bias_deg = 1.5;
  const Calibrator c(g, m);
  auto p = *synthetic_placement(0, 40, 35);
  const double ahead = c.locate(Method::kSvr, p.seen, "ball")->bearing_deg;
  EXPECT_NEAR(c.locate(Method::kSvr, p.seen, "ball", true)->bearing_deg, ahead + 1.5, 1e-9);
  p.seen.pan_deg = 20;
  EXPECT_NEAR(c.locate(Method::kSvr, p.seen, "ball")->bearing_deg, ahead + 20, 1e-9);
}

TEST(Calibrator, WithoutAModelEveryMethodIsGeometric) {
  const Calibrator c(GeometricModel({}, {}), std::nullopt);
  const auto p = *synthetic_placement(12, 50, 20);
  for (Method m : {Method::kSvr, Method::kHybrid, Method::kGeometric}) {
    const auto got = c.locate(m, p.seen, "ball");
    ASSERT_TRUE(got);
    EXPECT_NEAR(got->bearing_deg, 12, 0.01) << method_name(m);
  }
  EXPECT_EQ(parse_method("hybrid"), Method::kHybrid);
  EXPECT_THROW(parse_method("cubic"), std::invalid_argument);
}

TEST(CalibrationModel, SavedThenLoadedLocatesTheSameAndBadFilesAreNamed) {
  const auto train = synthetic_map({-16, -8, 0, 8, 16}, {30, 40, 50, 60}, {35, 50});
  const GeometricModel g({}, {});
  TrainReport r;
  CalibrationModel m = train_model(train, g, "ball", small_grid(), 1, &r);
  m.image_width_px = 320;
  m.image_height_px = 240;
  const auto dir = std::filesystem::temp_directory_path() / ("percept_cal_" + std::to_string(::getpid()));
  m.save(dir.string(), manifest_text(m, r, "synthetic", 1, 0.5, 3));
  const CalibrationModel back = CalibrationModel::load(dir.string());
  EXPECT_EQ(back.image_width_px, 320);
  EXPECT_DOUBLE_EQ(back.angle_bias_deg, m.angle_bias_deg);
  const auto p = *synthetic_placement(5, 44, 35);
  const Calibrator a(g, m), b(g, back);
  EXPECT_NEAR(a.locate(Method::kHybrid, p.seen, "ball")->bearing_deg, b.locate(Method::kHybrid, p.seen, "ball")->bearing_deg, 1e-4);
  std::ifstream manifest(dir / "manifest.yaml");
  std::string first;
  std::getline(manifest, first);
  EXPECT_EQ(first, "# percept-train calibration");
  std::ofstream(dir / "calibration.yml.gz", std::ios::trunc) << "not a model";
  try {
    CalibrationModel::load(dir.string());
    ADD_FAILURE() << "loaded a broken file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("calibration.yml.gz"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
  EXPECT_THROW(CalibrationModel::load(dir.string()), std::runtime_error);
}

}  // namespace
}  // namespace percept::calibration
