// perceptd's VisionStage on rendered frames: each object the frame shows
// comes out with its kind (teammates by our marker colour) and its box, which
// the calibrate stage's head model places near the truth; a frame the
// detector fails on comes back empty, counted, and the next goes on.
#include "vision/stage/vision_stage.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "calibration/calibration_stage.hpp"
#include "render/renderer.hpp"

namespace percept::vision {
namespace {

// Our robot at the origin, head 20 degrees down: the ball 60 cm ahead, a
// yellow robot ahead left and a blue one ahead right, markers in view, and
// the blue goal 200 cm ahead.
struct Scene {
  sim::RenderedFrame frame;
  double pan_deg = 0, tilt_deg = 20;
};
Scene scene() {
  const sim::Renderer r({}, {}, sim::FieldSpec{});
  sim::World w;
  w.self.pose = {0, 0, 0};
  w.self.pan_deg = 0;
  w.self.tilt_deg = 20;
  w.ball.pos_cm = {60, 5};
  w.robots.push_back({sim::Team::kYellow, 1, {105, 40, 180}, {}});
  w.robots.push_back({sim::Team::kBlue, 2, {115, -45, 90}, {}});
  return {r.render(w, {}, 1), 0, 20};
}

VisionConfig config(const std::string& team) {
  VisionConfig c;
  c.models_dir = PERCEPT_SOURCE_DIR "/models";
  c.team = team;
  return c;
}

capture::CameraFrame camera_frame(const cv::Mat& image, std::uint64_t number) {
  capture::CameraFrame f;
  f.number = number;
  f.t_capture_us = 1000 * static_cast<Micros>(number);
  f.image = image;
  return f;
}

// The frame's object of `kind` nearest `bearing_deg`, or nullptr.
const v1::Object* nearest(const v1::Frame& frame, v1::ObjectKind kind, double bearing_deg) {
  const v1::Object* best = nullptr;
  for (const auto& o : frame.objects()) {
    if (o.kind() == kind && (!best || std::abs(o.bearing_deg() - bearing_deg) < std::abs(best->bearing_deg() - bearing_deg))) {
      best = &o;
    }
  }
  return best;
}

TEST(VisionStage, EachObjectInViewComesOutOfItsKindNearItsTruth) {
  const Scene s = scene();
  const camera::Intrinsics intrinsics;
  for (const std::string team : {"yellow", "blue"}) {
    const VisionStage stage(config(team), intrinsics, camera::HeadGeometry{});
    const v1::Frame found = stage.detect(camera_frame(s.frame.image, 7), std::pair{s.pan_deg, s.tilt_deg});
    EXPECT_EQ(found.objects_size() > 0 ? found.objects(0).bearing_source() : v1::CAMERA, v1::SOURCE_UNSPECIFIED)
        << "the detector places nothing: the calibrate stage does";
    pipeline::FrameContext context;
    context.camera = camera_frame(s.frame.image, 7);
    context.head = pipeline::HeadPoseDeg{s.pan_deg, s.tilt_deg};
    context.out = found;
    calibration::CalibrationConfig geometric;
    geometric.method = "geometric";
    calibration::CalibrationStage(geometric, intrinsics, camera::HeadGeometry{}, std::nullopt).process(context);
    const v1::Frame& out = context.out;
    EXPECT_EQ(out.frame_number(), 7u);
    EXPECT_EQ(out.image_width_px(), 640u);
    EXPECT_FLOAT_EQ(out.head().tilt_deg(), 20.0f);
    EXPECT_EQ(out.timings_size(), 3) << "one per model";
    int shown = 0;
    for (const auto& t : s.frame.objects) {
      if (t.visible_fraction < 0.9) continue;
      ++shown;
      v1::ObjectKind kind = t.kind == sim::Kind::kGoal ? v1::GOAL : v1::BALL;
      if (sim::is_robot(t.kind)) {
        ASSERT_GT(t.marker_pixels, 0) << "the scene shows the markers";
        kind = (t.team == sim::Team::kYellow) == (team == "yellow") ? v1::TEAMMATE : v1::OPPONENT;
      }
      const v1::Object* o = nearest(out, kind, t.bearing_deg);
      ASSERT_NE(o, nullptr) << "kind " << kind << " at " << t.bearing_deg << " deg, our team " << team;
      EXPECT_EQ(o->bearing_source(), v1::CAMERA);
      if (kind == v1::GOAL) {
        EXPECT_EQ(o->id(), team == "blue" ? 0u : 1u) << "0: the goal of our colour";
      }
      // The bearing of the box's bottom centre on the floor, the range to
      // the object's front (a robot's centre lies its radius further).
      EXPECT_NEAR(o->bearing_deg(), t.bearing_deg, 4.0) << kind;
      EXPECT_NEAR(o->range_cm(), t.range_cm, 0.15 * t.range_cm) << kind;
      EXPECT_GT(o->confidence(), 0.5f);
      const cv::Rect box(o->box().x_px(), o->box().y_px(), o->box().width_px(), o->box().height_px());
      EXPECT_GE((box & t.box).area(), 0.5 * t.box.area()) << kind << " box " << box << " truth " << t.box;
    }
    EXPECT_EQ(shown, 4) << "the ball, both robots and the blue goal";
  }
}

TEST(VisionStage, AFrameTheDetectorFailsOnComesBackEmptyAndCounted) {
  const Scene s = scene();
  const VisionStage stage(config("yellow"), camera::Intrinsics{}, camera::HeadGeometry{});
  const cv::Mat two_channels(480, 640, CV_8UC2, cv::Scalar(90, 90));  // not BGR: the detector throws
  v1::Frame out;
  EXPECT_NO_THROW(out = stage.detect(camera_frame(two_channels, 1), std::pair{0.0, 20.0}));
  EXPECT_EQ(out.frame_number(), 1u);
  EXPECT_EQ(out.objects_size(), 0);
  EXPECT_EQ(stage.errors(), 1u);
  out = stage.detect(camera_frame(s.frame.image, 2), std::pair{s.pan_deg, s.tilt_deg});
  EXPECT_EQ(stage.errors(), 1u);
  EXPECT_NE(nearest(out, v1::BALL, 0), nullptr) << "the next frame as ever";
}

}  // namespace
}  // namespace percept::vision
