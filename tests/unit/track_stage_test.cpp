// The track stage on synthetic objects with known motion: velocities in
// cm/s, ids through crossings and gaps, the head's and the body's own
// motion taken out, the lifecycle counts, the fuzzy velocity's difP, and bad
// input counted.
#include "tracking/track_stage.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace percept::tracking {
namespace {

constexpr double kFps = 30;
constexpr double kBallZ = 2.15;  // the ball's centre above the floor

struct Truth {
  v1::ObjectKind kind = v1::BALL;
  Eigen::Vector2d p_cm;  // robot frame
};

// Frames of synthetic objects: polar position (noisy when asked), and the
// centroid where the camera at the frame's head pose sees them.
class Feed {
 public:
  explicit Feed(TrackingConfig c = {}) : config(c), stage(c, camera::Intrinsics{}, camera::HeadGeometry{}) {}

  v1::Frame& frame(std::uint64_t number, const std::vector<Truth>& objects, double pan_deg = 0,
                   std::optional<capture::FieldPose> pose = std::nullopt) {
    ctx = pipeline::FrameContext{};
    ctx.camera.number = number;
    ctx.camera.t_capture_us = t0_us + static_cast<Micros>(std::llround(static_cast<double>(number) * 1e6 / kFps));
    ctx.head = pipeline::HeadPoseDeg{pan_deg, 25};
    ctx.field_pose = pose;
    ctx.out.set_image_width_px(640);
    ctx.out.set_image_height_px(480);
    const Eigen::Isometry3d cam = camera::HeadGeometry{}.camera_in_robot(pan_deg, 25);
    for (const auto& t : objects) {
      auto* o = ctx.out.add_objects();
      o->set_kind(t.kind);
      o->set_bearing_deg(static_cast<float>(std::atan2(t.p_cm.y(), t.p_cm.x()) * 180 / std::numbers::pi + noise(bearing_sd)));
      o->set_range_cm(static_cast<float>(t.p_cm.norm() * (1 + noise(range_frac_sd))));
      o->set_bearing_source(v1::CAMERA);
      o->set_range_source(v1::CAMERA);
      if (const auto px = camera::robot_to_pixel(camera::CameraModel{}, cam, {t.p_cm.x(), t.p_cm.y(), kBallZ})) {
        o->mutable_centroid()->set_x_px(static_cast<float>(px->x()));
        o->mutable_centroid()->set_y_px(static_cast<float>(px->y()));
      }
    }
    stage.process(ctx);
    return ctx.out;
  }

  double noise(double sd) { return sd > 0 ? std::normal_distribution<double>(0, sd)(rng) : 0; }

  TrackingConfig config;
  TrackStage stage;
  pipeline::FrameContext ctx;
  Micros t0_us = 5'000'000;
  double bearing_sd = 0, range_frac_sd = 0;
  std::mt19937_64 rng{42};
};

Eigen::Vector2d at(const Eigen::Vector2d& p0, const Eigen::Vector2d& v, std::uint64_t n) {
  return p0 + v * (static_cast<double>(n) / kFps);
}

TEST(TrackStage, ConstantVelocityTargetGivesItsVelocity) {
  TrackingConfig c;
  c.accel_sigma_cm_s2 = 30;  // the target does not accelerate: less process noise, a smoother velocity
  Feed feed(c);
  feed.bearing_sd = 1.0;  // the default noise settings' size
  feed.range_frac_sd = 0.03;
  const Eigen::Vector2d p0(150, -30), v(-40, 25);
  double err2 = 0;
  Eigen::Vector2d sum(0, 0);
  int n_err = 0;
  for (std::uint64_t n = 1; n <= 120; ++n) {
    const v1::Frame& f = feed.frame(n, {{v1::BALL, at(p0, v, n)}});
    ASSERT_EQ(f.objects_size(), 1);
    if (n > 60) {  // after the filter settled
      const Eigen::Vector2d e(f.objects(0).vx_cm_s() - v.x(), f.objects(0).vy_cm_s() - v.y());
      err2 += e.squaredNorm();
      sum += e;
      ++n_err;
    }
  }
  EXPECT_LT(std::sqrt(err2 / n_err), 8.0) << "RMS velocity error, cm/s, of a 47 cm/s target";
  EXPECT_LT((sum / n_err).norm(), 4.0) << "mean velocity error (bias), cm/s";
  EXPECT_EQ(feed.stage.figures().started, 1u) << "one object, one track";
  EXPECT_EQ(feed.ctx.out.objects(0).id(), 1u) << "the ball's id is its track number";
  EXPECT_TRUE(feed.ctx.out.objects(0).track_confirmed());
  EXPECT_EQ(feed.ctx.out.objects(0).track_age_frames(), 120u);
}

TEST(TrackStage, CrossingTargetsKeepTheirIds) {
  Feed feed;
  feed.bearing_sd = 0.5;
  feed.range_frac_sd = 0.02;
  // A goes left, B right; they pass 10 cm apart in x, at the same y, at frame 30.
  const Eigen::Vector2d a0(100, -60), av(0, 60), b0(110, 60), bv(0, -60);
  std::uint32_t id_a = 0, id_b = 0;
  for (std::uint64_t n = 0; n <= 60; ++n) {
    const v1::Frame& f = feed.frame(n, {{v1::BALL, at(a0, av, n)}, {v1::BALL, at(b0, bv, n)}});
    if (n == 0) {
      id_a = f.objects(0).id();
      id_b = f.objects(1).id();
      ASSERT_NE(id_a, id_b);
      continue;
    }
    EXPECT_EQ(f.objects(0).id(), id_a) << "frame " << n;
    EXPECT_EQ(f.objects(1).id(), id_b) << "frame " << n;
  }
  EXPECT_NEAR(feed.ctx.out.objects(0).vy_cm_s(), 60, 15);
  EXPECT_NEAR(feed.ctx.out.objects(1).vy_cm_s(), -60, 15);
}

TEST(TrackStage, TrackSurvivesAFiveFrameGapAndItsIdComesBack) {
  Feed feed;
  const Eigen::Vector2d p0(120, 20), v(30, -20);
  std::uint32_t id = 0;
  for (std::uint64_t n = 0; n < 20; ++n) id = feed.frame(n, {{v1::BALL, at(p0, v, n)}}).objects(0).id();
  for (std::uint64_t n = 20; n < 25; ++n) EXPECT_EQ(feed.frame(n, {}).objects_size(), 0);
  const v1::Frame& back = feed.frame(25, {{v1::BALL, at(p0, v, 25)}});
  EXPECT_EQ(back.objects(0).id(), id);
  EXPECT_EQ(feed.stage.figures().started, 1u);
  EXPECT_NEAR(back.objects(0).vx_cm_s(), 30, 3);
}

TEST(TrackStage, ATrackOutOfViewCoastsUntilTheHeadLooksBack) {
  // The ball 80 cm ahead; the head looks 70 deg left for 15 frames (more
  // than end_misses, under max_coast_s), then back.
  for (const bool coast : {true, false}) {
    TrackingConfig c;
    c.coast_out_of_view = coast;
    Feed feed(c);
    const Truth ball{v1::BALL, {80, 0}};
    std::uint32_t id = 0;
    for (std::uint64_t n = 0; n < 10; ++n) id = feed.frame(n, {ball}).objects(0).id();
    for (std::uint64_t n = 10; n < 25; ++n) feed.frame(n, {}, 70);
    const std::uint32_t back = feed.frame(25, {ball}).objects(0).id();
    if (coast) {
      EXPECT_EQ(back, id) << "out of view, the track took no misses";
    } else {
      EXPECT_NE(back, id) << "without coasting, 15 misses end it";
    }
  }
}

TEST(TrackStage, StaticBallWhileTheHeadPansKeepsZeroVelocity) {
  Feed feed;
  const Eigen::Vector2d ball(90, 15);
  for (std::uint64_t n = 0; n <= 30; ++n) {
    const double pan = -15 + static_cast<double>(n);  // 30 deg/s
    const v1::Frame& f = feed.frame(n, {{v1::BALL, ball}}, pan);
    ASSERT_EQ(f.objects_size(), 1);
    const auto& o = f.objects(0);
    if (n > 0) {
      EXPECT_NEAR(o.vx_cm_s(), 0, 0.5) << n;
      EXPECT_NEAR(o.vy_cm_s(), 0, 0.5) << n;
      EXPECT_GT(o.velocity().low(), 0.99) << "frame " << n << ": the head's own motion is taken out of difP";
    }
  }
  // The image motion the stage took out: about f * 1 deg = 9.7 px a frame.
  Feed raw;
  const double x0 = raw.frame(0, {{v1::BALL, ball}}, -15).objects(0).centroid().x_px();
  const double x1 = raw.frame(1, {{v1::BALL, ball}}, -14).objects(0).centroid().x_px();
  EXPECT_GT(std::abs(x1 - x0), 8.0) << "the ball moves in the image";
}

TEST(TrackStage, TheRobotsOwnMotionIsTakenOutWhenItsPoseIsKnown) {
  // The robot drives forward at 50 cm/s toward a ball standing still 150 cm ahead.
  for (const bool pose_known : {true, false}) {
    Feed feed;
    double vx = 0;
    for (std::uint64_t n = 0; n <= 40; ++n) {
      const double x = 50.0 * static_cast<double>(n) / kFps;
      std::optional<capture::FieldPose> pose;
      if (pose_known) pose = capture::FieldPose{x - 100, 0, 0};
      vx = feed.frame(n, {{v1::BALL, {150 - x, 5}}}, 0, pose).objects(0).vx_cm_s();
    }
    if (pose_known) {
      EXPECT_NEAR(vx, 0, 1) << "over the floor the ball stands still";
    } else {
      EXPECT_NEAR(vx, -50, 2) << "relative to the robot the ball comes at 50 cm/s";
    }
  }
}

TEST(TrackStage, TurningInPlaceDoesNotMoveAStaticBall) {
  Feed feed;
  Eigen::Vector2d v;
  for (std::uint64_t n = 0; n <= 30; ++n) {
    const double heading = 2.0 * static_cast<double>(n);  // 60 deg/s to the left
    const double th = (20 - heading) * std::numbers::pi / 180;  // the ball at 20 deg on the field
    const v1::Frame& f = feed.frame(n, {{v1::BALL, {100 * std::cos(th), 100 * std::sin(th)}}}, 0,
                                    capture::FieldPose{0, 0, heading});
    v = {f.objects(0).vx_cm_s(), f.objects(0).vy_cm_s()};
  }
  EXPECT_LT(v.norm(), 1.0);
}

TEST(TrackStage, ConfirmationAndEndingCounts) {
  TrackingConfig c;
  c.confirm_hits = 3;
  c.end_misses = 4;
  c.tentative_end_misses = 2;
  Feed feed(c);
  const Truth ball{v1::BALL, {100, 0}};
  EXPECT_FALSE(feed.frame(0, {ball}).objects(0).track_confirmed());
  EXPECT_FALSE(feed.frame(1, {ball}).objects(0).track_confirmed());
  EXPECT_TRUE(feed.frame(2, {ball}).objects(0).track_confirmed()) << "the third hit confirms";
  for (std::uint64_t n = 3; n < 6; ++n) feed.frame(n, {});
  EXPECT_EQ(feed.stage.figures().live, 1u) << "three misses: still there";
  feed.frame(6, {});
  EXPECT_EQ(feed.stage.figures().live, 0u) << "the fourth ends it";
  EXPECT_EQ(feed.stage.figures().ended, 1u);
  // A tentative track ends at its second miss.
  EXPECT_EQ(feed.frame(7, {ball}).objects(0).id(), 2u);
  feed.frame(8, {});
  EXPECT_EQ(feed.stage.figures().live, 1u);
  feed.frame(9, {});
  EXPECT_EQ(feed.stage.figures().live, 0u);
  EXPECT_EQ(feed.stage.figures().started, 2u);
  EXPECT_EQ(feed.stage.figures().ended, 2u);
}

TEST(TrackStage, RobotsKeepTheirIdsAndGetAVelocity) {
  Feed feed;
  v1::Frame f;
  for (std::uint64_t n = 0; n <= 20; ++n) {
    f = feed.frame(n, {{v1::OPPONENT, {150, 0.0 + static_cast<double>(n)}}, {v1::GOAL, {250, 10}}});
  }
  EXPECT_EQ(f.objects(0).id(), 0u) << "a robot's id is its team number, not a track's";
  EXPECT_EQ(f.objects(1).id(), 0u) << "goals keep their 0/1";
  EXPECT_NEAR(f.objects(0).vy_cm_s(), 30, 3);
  EXPECT_NE(feed.stage.last_track_ids()[0], 0u) << "robots are tracked all the same";
}

TEST(TrackStage, FuzzyVelocityIsTheCentroidDisplacementPerFrame) {
  // Head still, no pose: the displacement between sightings, per frame.
  Feed feed;
  auto frame_at = [&](std::uint64_t n, double x_px) -> const v1::Object& {
    feed.ctx = pipeline::FrameContext{};
    auto& c = feed.ctx;
    c.camera.number = n;
    c.camera.t_capture_us = static_cast<Micros>(n) * 33'333;
    c.head = pipeline::HeadPoseDeg{0, 25};
    c.out.set_image_width_px(640);
    c.out.set_image_height_px(480);  // diagonal 800 px
    auto* o = c.out.add_objects();
    o->set_kind(v1::BALL);
    o->set_bearing_deg(0);
    o->set_range_cm(100);
    o->set_bearing_source(v1::CAMERA);
    o->mutable_centroid()->set_x_px(static_cast<float>(x_px));
    o->mutable_centroid()->set_y_px(240);
    feed.stage.process(c);
    return c.out.objects(0);
  };
  const auto& first = frame_at(1, 100);
  EXPECT_EQ(first.velocity().low() + first.velocity().medium() + first.velocity().high(), 0) << "no n-1: unknown";
  const auto& medium = frame_at(2, 116);  // 16 px = 0.02 of the diagonal
  EXPECT_NEAR(medium.velocity().medium(), 1, 1e-3);
  const auto& gap = frame_at(4, 148);  // two frames, 32 px: still 16 px a frame
  EXPECT_NEAR(gap.velocity().medium(), 1, 1e-3);
  const auto& high = frame_at(5, 148 + 48);  // 48 px = 0.06
  EXPECT_NEAR(high.velocity().high(), 1, 1e-3);
  const auto& low = frame_at(6, 196 + 2);
  EXPECT_NEAR(low.velocity().low(), 1, 1e-3);
}

TEST(TrackStage, BadInputIsCountedNotFatal) {
  Feed feed;
  feed.frame(1, {{v1::BALL, {100, 0}}});
  // A NaN range, an infinite bearing and a negative range: counted, left as they came.
  feed.ctx = {};
  auto& c = feed.ctx;
  c.camera.number = 2;
  c.camera.t_capture_us = feed.t0_us + 66'667;
  for (const auto& [bearing, range] : {std::pair{0.0f, std::numeric_limits<float>::quiet_NaN()},
                                       std::pair{std::numeric_limits<float>::infinity(), 50.0f}, std::pair{0.0f, -5.0f}}) {
    auto* o = c.out.add_objects();
    o->set_kind(v1::BALL);
    o->set_bearing_deg(bearing);
    o->set_range_cm(range);
    o->set_bearing_source(v1::CAMERA);
  }
  auto* no_position = c.out.add_objects();  // no head pose: no bearing or range
  no_position->set_kind(v1::BALL);
  feed.stage.process(c);
  EXPECT_EQ(feed.stage.figures().bad_objects, 3u);
  EXPECT_EQ(feed.stage.figures().untracked, 1u);
  for (const auto& o : c.out.objects()) EXPECT_EQ(o.track_age_frames(), 0u);
  // The same capture time again: counted, the track goes on.
  const std::uint32_t id = feed.frame(3, {{v1::BALL, {100, 0}}}).objects(0).id();
  feed.t0_us -= 33'333;  // frame 4 at frame 3's time
  EXPECT_EQ(feed.frame(4, {{v1::BALL, {100, 0}}}).objects(0).id(), id);
  EXPECT_EQ(feed.stage.figures().zero_dt, 1u);
  // Time going backwards: every track dropped, counted, a new id.
  feed.t0_us -= 1'000'000;
  EXPECT_NE(feed.frame(5, {{v1::BALL, {100, 0}}}).objects(0).id(), id);
  EXPECT_EQ(feed.stage.figures().resets, 1u);
  EXPECT_TRUE(std::isfinite(feed.ctx.out.objects(0).vx_cm_s()));
}

TEST(TrackStage, SettingsOutOfRangeAreRefused) {
  TrackingConfig c;
  c.gate_chi2 = 0;
  EXPECT_THROW(TrackStage(c, {}, {}), std::invalid_argument);
  c = {};
  c.fuzzy.medium_peak = 0.001;
  EXPECT_THROW(TrackStage(c, {}, {}), std::invalid_argument);
  c = {};
  c.confirm_hits = 0;
  EXPECT_THROW(TrackStage(c, {}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace percept::tracking
