// FrameFusion and the "fuse" stage on whole frames: an object paired with
// the beam it stands in, an IR range that belongs to something else, IR-only
// obstacles, a link that is down, an object the camera could not place.
#include "fusion/fusion_stage.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace percept::fusion {
namespace {

v1::Object camera_object(double bearing_deg, double range_cm) {
  v1::Object o;
  o.set_kind(v1::BALL);
  o.set_bearing_deg(static_cast<float>(bearing_deg));
  o.set_range_cm(static_cast<float>(range_cm));
  o.set_bearing_source(v1::CAMERA);
  o.set_range_source(v1::CAMERA);
  return o;
}

IrRanges nothing_in_range() { return {}; }  // every beam invalid

TEST(FrameFusion, BeamPointsAroundTheMassCentre) {
  const FrameFusion f({}, {});
  const Reading s1 = f.beam_reading(0, {20.0, true});  // S1 at 60 deg, 9 cm out: radial
  EXPECT_NEAR(s1.bearing_deg, 60.0, 0.01);  // the mount is at (4.5, 7.79): 8.996 cm out
  EXPECT_NEAR(s1.range_cm, 29.0, 0.01);
  EXPECT_FALSE(f.beam_reading(0, {20.0, false}).present);
  EXPECT_EQ(f.beam_of(2.0, 40.0), std::optional<std::size_t>(2));    // 1.4 cm off S3's axis
  EXPECT_EQ(f.beam_of(-29.0, 50.0), std::optional<std::size_t>(3));  // near S4
  EXPECT_EQ(f.beam_of(15.0, 40.0), std::nullopt);                    // between S2 and S3
}

TEST(FrameFusion, ObjectInABeamIsFusedByTheRules) {
  const FrameFusion fusion({}, {});
  v1::Frame frame;
  *frame.add_objects() = camera_object(2.0, 42.0);
  IrRanges ir = nothing_in_range();
  ir[2] = {31.0, true};  // S3: 40 cm from the mass centre, agrees with the camera's 42
  FusionCounts c;
  fusion.fuse(frame, ir, c);
  ASSERT_EQ(frame.objects_size(), 1);  // the beam is explained: no obstacle
  const v1::Object& o = frame.objects(0);
  // d = 40 is CLOSE alone: R5 range = d(S3), R6 angle = (2 + 0) / 2.
  EXPECT_NEAR(o.range_cm(), 40.0, 1e-4);
  EXPECT_EQ(o.range_source(), v1::IR);
  EXPECT_NEAR(o.bearing_deg(), 1.0, 1e-4);
  EXPECT_EQ(o.bearing_source(), v1::FUSED);
  EXPECT_EQ(o.ir_sensor(), 3u);
  EXPECT_EQ(c.objects, 1u);
  EXPECT_EQ(c.with_ir, 1u);
}

TEST(FrameFusion, BeamSeeingSomethingElseBecomesAnObstacle) {
  const FrameFusion fusion({}, {});
  v1::Frame frame;
  *frame.add_objects() = camera_object(2.0, 60.0);
  IrRanges ir = nothing_in_range();
  ir[2] = {14.0, true};  // 23 cm: something between the robot and the ball
  FusionCounts c;
  fusion.fuse(frame, ir, c);
  ASSERT_EQ(frame.objects_size(), 2);
  const v1::Object& ball = frame.objects(0);
  EXPECT_EQ(ball.bearing_source(), v1::CAMERA);
  EXPECT_EQ(ball.range_source(), v1::CAMERA);
  EXPECT_FLOAT_EQ(ball.range_cm(), 60.0f);
  EXPECT_EQ(ball.ir_sensor(), 0u);
  const v1::Object& near = frame.objects(1);
  EXPECT_EQ(near.kind(), v1::OBSTACLE);
  EXPECT_NEAR(near.range_cm(), 23.0, 1e-4);  // VERYCLOSE: R3
  EXPECT_NEAR(near.bearing_deg(), 0.0, 1e-4);  // R4 needs the camera: the IR's angle
  EXPECT_EQ(near.range_source(), v1::IR);
  EXPECT_EQ(near.bearing_source(), v1::IR);
  EXPECT_EQ(near.ir_sensor(), 3u);
  EXPECT_EQ(c.ir_obstacles, 1u);
}

TEST(FrameFusion, LinkDownLeavesTheCamera) {
  const FrameFusion fusion({}, {});
  v1::Frame frame;
  *frame.add_objects() = camera_object(-30.0, 40.0);
  FusionCounts c;
  fusion.fuse(frame, std::nullopt, c);
  ASSERT_EQ(frame.objects_size(), 1);
  EXPECT_EQ(frame.objects(0).bearing_source(), v1::CAMERA);
  EXPECT_EQ(frame.objects(0).range_source(), v1::CAMERA);
  EXPECT_FLOAT_EQ(frame.objects(0).bearing_deg(), -30.0f);
  EXPECT_FLOAT_EQ(frame.objects(0).range_cm(), 40.0f);
}

TEST(FrameFusion, UnplacedObjectKeepsNoSourceAndObstaclesCanBeOff) {
  FusionConfig config;
  config.ir_obstacles = false;
  const FrameFusion fusion(config, {});
  v1::Frame frame;
  frame.add_objects()->set_kind(v1::GOAL);  // no head pose: no bearing, no range
  IrRanges ir = nothing_in_range();
  ir[0] = {30.0, true};
  FusionCounts c;
  fusion.fuse(frame, ir, c);
  ASSERT_EQ(frame.objects_size(), 1);
  EXPECT_EQ(frame.objects(0).bearing_source(), v1::SOURCE_UNSPECIFIED);
  EXPECT_EQ(frame.objects(0).ir_sensor(), 0u);
  EXPECT_EQ(c.objects, 0u);
}

TEST(FusionStage, FusesTheContextAndCounts) {
  FusionStage stage({}, {});
  EXPECT_EQ(stage.name(), "fuse");
  pipeline::FrameContext ctx;
  *ctx.out.add_objects() = camera_object(std::nan(""), 40.0);
  IrRanges ir = nothing_in_range();
  ir[4] = {70.0, true};  // S5, 79 cm at -60 deg: FAR, both from the IR
  ctx.ir = ir;
  stage.process(ctx);
  ASSERT_EQ(ctx.out.objects_size(), 2);
  const v1::Object& o = ctx.out.objects(1);
  EXPECT_NEAR(o.bearing_deg(), -60.0, 0.01);
  EXPECT_NEAR(o.range_cm(), 79.0, 0.01);
  EXPECT_EQ(o.bearing_source(), v1::IR);
  const FusionCounts c = stage.counts();
  EXPECT_EQ(c.bad_inputs, 1u);
  EXPECT_EQ(c.ir_obstacles, 1u);
}

TEST(FusionStage, BadSettingsAreRefused) {
  FusionConfig config;
  config.sets.shadow_to_cm = 10;  // below veryclose_from_cm
  EXPECT_THROW(FusionStage(config, {}), std::invalid_argument);
}

}  // namespace
}  // namespace percept::fusion
