#include <gtest/gtest.h>

#include <optional>

#include "camera/head_geometry.hpp"
#include "render/renderer.hpp"
#include "vision/detector/ground_prior.hpp"

namespace percept::vision {
namespace {

const sim::ObjectTruth* ball_of(const sim::RenderedFrame& f) {
  for (const auto& t : f.objects) {
    if (t.kind == sim::Kind::kBall) return &t;
  }
  return nullptr;
}

// The sphere fitted to one rendered ball's box has the ball's diameter, and
// predicts the box height of the ball at other tilts, distances and
// bearings from the row its box ends on, to 5 %.
TEST(GroundPrior, PredictsTheRenderedBallsHeightAtItsRow) {
  const camera::Intrinsics k;
  sim::RenderOptions clean;
  clean.noise = clean.vignetting = clean.motion_blur = false;
  const sim::Renderer r(k, {}, sim::FieldSpec{});
  const camera::CameraModel cam(k);
  const auto render_ball = [&](double tilt, double dist, double side) {
    sim::World w;
    w.self.pose = {0, 0, 0};
    w.self.tilt_deg = tilt;
    w.ball.pos_cm = {dist, side};
    const auto f = r.render(w, clean, 1);
    const auto* b = ball_of(f);
    return b && b->visible_fraction >= 0.9 && b->box.y + b->box.height < k.height_px ? std::optional(b->box) : std::nullopt;
  };
  const auto one = render_ball(35, 75, 0);
  ASSERT_TRUE(one);
  const auto size = GroundPrior::fit_size(Shape::kSphere, cam, r.head().camera_in_robot(0, 35), *one);
  ASSERT_TRUE(size);
  EXPECT_NEAR(*size, 2 * sim::FieldSpec{}.ball_radius_cm, 0.3);  // the ball's diameter
  int checked = 0;
  for (double tilt : {20.0, 35.0, 50.0}) {
    const auto pose = r.head().camera_in_robot(0, tilt);
    const GroundPrior prior(cam, pose, {Shape::kSphere, *size});
    for (double dist = 25; dist <= 150; dist += 12.5) {
      for (double side : {-15.0, 0.0, 15.0}) {
        const auto b = render_ball(tilt, dist, side);
        if (!b) continue;
        const auto range = prior.height_range(b->y + b->height - 1);
        ASSERT_TRUE(range) << "tilt " << tilt << " dist " << dist;
        EXPECT_GE(b->height, range->first * 0.95 - 1) << "tilt " << tilt << " dist " << dist << " side " << side;
        EXPECT_LE(b->height, range->second * 1.05 + 1) << "tilt " << tilt << " dist " << dist << " side " << side;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 30);
  // Box profiles fitted to the smallest and largest box the prior predicts
  // at a row (over the columns) bracket the size it was made with.
  const auto pose = r.head().camera_in_robot(0, 40);
  const GroundPrior boxes(cam, pose, {Shape::kBox, 15});
  const auto h = boxes.height_range(400);
  ASSERT_TRUE(h);
  const auto fit = [&](double height) {
    const int px = static_cast<int>(std::lround(height));
    return GroundPrior::fit_size(Shape::kBox, cam, pose, cv::Rect(300, 401 - px, 40, px));
  };
  const auto small = fit(h->first), large = fit(h->second);
  ASSERT_TRUE(small && large);
  EXPECT_LE(*small, 15 * 1.02);
  EXPECT_GE(*large, 15 * 0.98);
}

TEST(GroundPrior, NoObjectsAboveTheHorizonAndBandsOnlyWhereTheSizeFits) {
  const camera::CameraModel cam;
  const camera::HeadGeometry head;
  const GroundPrior prior(cam, head.camera_in_robot(0, 15), {Shape::kBox, 4.3});
  EXPECT_FALSE(prior.height_range(0));  // the top row looks above the horizon at 15 degrees down
  const auto near = prior.height_range(470);
  const auto far = prior.height_range(260);
  ASSERT_TRUE(near && far);
  EXPECT_GT(near->first, 1.5 * far->second);  // nearer the bottom, larger
  // A window for an object of the bottom row's size: only rows near the bottom.
  const double h = near->first;
  const auto rows = prior.window_rows(h * 1.15, h, 0.2);
  ASSERT_FALSE(rows.empty());
  EXPECT_GT(rows.front().first, 300);
  EXPECT_EQ(rows.back().second, 480 - static_cast<int>(std::ceil(h * 1.15)));
  // Windows may pass the bottom edge when asked to.
  EXPECT_GT(prior.window_rows(h * 1.15, h, 0.2, 20).back().second, rows.back().second);
}

// A prior made from floor samples shared between models is the prior made
// on its own; and one made for another pan of the head is the same, row
// for row (the floor looks the same from every pan), which is why the
// detector keeps one prior for every pan of a tilt.
TEST(GroundPrior, FromSharedFloorSamplesAndAnyPanIsTheSamePrior) {
  const sim::Renderer r({}, {}, sim::FieldSpec{});
  const camera::CameraModel cam;
  const Eigen::Isometry3d ahead = r.head().camera_in_robot(0, 30), aside = r.head().camera_in_robot(25, 30);
  const FloorSamples floor(cam, ahead);
  for (const Profile profile : {Profile{Shape::kBox, 15.4}, Profile{Shape::kSphere, 4.3}}) {
    const GroundPrior alone(cam, ahead, profile), shared(cam, profile, floor), panned(cam, aside, profile);
    int rows = 0;
    for (int row = 0; row < 720; ++row) {
      const auto a = alone.height_range(row), s = shared.height_range(row), p = panned.height_range(row);
      ASSERT_EQ(a.has_value(), s.has_value()) << row;
      ASSERT_EQ(a.has_value(), p.has_value()) << row;
      if (!a) continue;
      ++rows;
      EXPECT_EQ(a->first, s->first);
      EXPECT_EQ(a->second, s->second);
      EXPECT_NEAR(a->first, p->first, 1e-6 * a->first) << row;
      EXPECT_NEAR(a->second, p->second, 1e-6 * a->second) << row;
    }
    EXPECT_GT(rows, 300);
  }
}

}  // namespace
}  // namespace percept::vision
