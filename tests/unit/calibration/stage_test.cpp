// The calibrate stage: objects of a frame of any capture size get their
// place at the head pose of the context; without a head pose they keep none.
#include <gtest/gtest.h>

#include "calibration/calibration_stage.hpp"
#include "synthetic_placements.hpp"

namespace percept::calibration {
namespace {

pipeline::FrameContext context_with(const Placement& p, double scale) {
  pipeline::FrameContext c;
  c.camera.image = cv::Mat(static_cast<int>(480 * scale), static_cast<int>(640 * scale), CV_8UC3);
  c.head = pipeline::HeadPoseDeg{p.seen.pan_deg, p.seen.tilt_deg};
  auto* o = c.out.add_objects();
  o->set_kind(v1::BALL);
  o->mutable_box()->set_x_px(static_cast<int>(std::lround(p.seen.box.x * scale)));
  o->mutable_box()->set_y_px(static_cast<int>(std::lround(p.seen.box.y * scale)));
  o->mutable_box()->set_width_px(static_cast<int>(std::lround(p.seen.box.width * scale)));
  o->mutable_box()->set_height_px(static_cast<int>(std::lround(p.seen.box.height * scale)));
  o->mutable_centroid()->set_x_px(static_cast<float>(p.seen.centroid.x * scale));
  o->mutable_centroid()->set_y_px(static_cast<float>(p.seen.centroid.y * scale));
  return c;
}

TEST(CalibrationStage, PlacesObjectsAtEveryCaptureSize) {
  CalibrationConfig config;
  config.method = "geometric";
  CalibrationStage stage(config, camera::Intrinsics{}, camera::HeadGeometry{}, std::nullopt);
  EXPECT_EQ(stage.name(), "calibrate");
  const auto p = *testing::synthetic_placement(-12, 48, 35);
  for (double scale : {1.0, 0.5}) {
    auto c = context_with(p, scale);
    stage.process(c);
    const auto& o = c.out.objects(0);
    EXPECT_EQ(o.bearing_source(), v1::CAMERA);
    EXPECT_EQ(o.range_source(), v1::CAMERA);
    // Whole pixels at half size: within what a pixel is worth there.
    EXPECT_NEAR(o.bearing_deg(), -12, scale == 1.0 ? 0.1 : 0.3) << scale;
    EXPECT_NEAR(o.range_cm(), 48, scale == 1.0 ? 0.3 : 1.5) << scale;
  }
}

TEST(CalibrationStage, NoHeadPoseNoPlaceAndTheHorizonIsCounted) {
  CalibrationConfig config;
  config.method = "geometric";
  CalibrationStage stage(config, camera::Intrinsics{}, camera::HeadGeometry{}, std::nullopt);
  auto c = context_with(*testing::synthetic_placement(0, 40, 35), 1);
  c.head.reset();
  stage.process(c);
  EXPECT_EQ(c.out.objects(0).bearing_source(), v1::SOURCE_UNSPECIFIED);
  c.head = pipeline::HeadPoseDeg{0, -30};  // looking up: the box's bottom is sky
  stage.process(c);
  EXPECT_EQ(c.out.objects(0).bearing_source(), v1::SOURCE_UNSPECIFIED);
  EXPECT_EQ(stage.unplaced(), 1u);
}

TEST(CalibrationStage, ALearnedMethodWithoutItsModelFolderIsRefused) {
  CalibrationConfig config;
  config.method = "hybrid";
  config.model = "no-such-model";
  EXPECT_THROW(CalibrationStage(config, camera::Intrinsics{}, camera::HeadGeometry{}, "/nonexistent"), std::runtime_error);
  EXPECT_EQ(class_of(v1::BALL), "ball");
  EXPECT_EQ(class_of(v1::OPPONENT), "robot");
  EXPECT_EQ(class_of(v1::GOAL), "goal");
}

}  // namespace
}  // namespace percept::calibration
