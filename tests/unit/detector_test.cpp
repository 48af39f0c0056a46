#include <gtest/gtest.h>

#include <algorithm>

#include "render/renderer.hpp"
#include "vision/detector/detector.hpp"

namespace percept::vision {
namespace {

// The shipped ball model on a rendered frame: a ball 60 cm ahead.
TEST(Detector, MinConfidenceDropsTheLessSureDetectionsOnly) {
  const Detector detector = Detector::load(PERCEPT_SOURCE_DIR "/models", {"ball"});
  const sim::Renderer r({}, {}, sim::FieldSpec{});
  sim::World w;
  w.self.pose = {0, 0, 0};
  w.self.tilt_deg = 30;
  w.ball.pos_cm = {60, 5};
  const auto frame = r.render(w, {}, 1);
  const Eigen::Isometry3d pose = r.head().camera_in_robot(w.self.pan_deg, w.self.tilt_deg);
  DetectOptions o;
  const auto all = detector.detect(frame.image, o, &pose);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].cls, "ball");
  EXPECT_GT(all[0].confidence, 0.5) << "the SVM stage's own threshold";
  o.min_confidence = 0.5;
  EXPECT_EQ(detector.detect(frame.image, o, &pose).size(), 1u) << "up to 0.5 nothing changes";
  o.min_confidence = std::min(1.0, all[0].confidence + 1e-6);
  EXPECT_TRUE(detector.detect(frame.image, o, &pose).empty());
}

}  // namespace
}  // namespace percept::vision
