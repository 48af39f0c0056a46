#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <opencv2/calib3d.hpp>

#include "camera/head_geometry.hpp"

namespace percept::camera {
namespace {

TEST(CameraModel, ProjectsAsOpenCvDoes) {
  const Intrinsics k;
  const CameraModel cam(k);
  const cv::Matx33d K(k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1);
  const std::vector<double> dist{k.k1, k.k2, 0, 0};
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<cv::Point3d> pts;
  for (int i = 0; i < 200; ++i) pts.emplace_back(u(rng) * 50, u(rng) * 40, 20 + (u(rng) + 1) * 100);
  std::vector<cv::Point2d> theirs;
  cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, dist, theirs);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto ours = cam.project({pts[i].x, pts[i].y, pts[i].z});
    ASSERT_TRUE(ours);
    EXPECT_NEAR(ours->x(), theirs[i].x, 1e-6);
    EXPECT_NEAR(ours->y(), theirs[i].y, 1e-6);
  }
  EXPECT_FALSE(cam.project({0, 0, -1})) << "behind the camera";
}

TEST(CameraModel, RaysUndoProjectionAndAgreeWithOpenCv) {
  const Intrinsics k;
  const CameraModel cam(k);
  const cv::Matx33d K(k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1);
  const std::vector<double> dist{k.k1, k.k2, 0, 0};
  for (double x = 0; x < 640; x += 37) {
    for (double y = 0; y < 480; y += 31) {
      const Eigen::Vector3d r = cam.ray({x, y});
      const auto back = cam.project(r * 100.0);
      ASSERT_TRUE(back);
      EXPECT_NEAR(back->x(), x, 1e-6);
      EXPECT_NEAR(back->y(), y, 1e-6);
      std::vector<cv::Point2d> in{{x, y}}, out;
      cv::undistortPoints(in, out, K, dist);
      EXPECT_NEAR(r.x() / r.z(), out[0].x, 1e-5);
      EXPECT_NEAR(r.y() / r.z(), out[0].y, 1e-5);
    }
  }
}

TEST(CameraModel, ResizedKeepsTheFieldOfView) {
  const Intrinsics k;
  const Intrinsics small = k.resized(320, 240);
  const CameraModel a(k), b(small);
  const Eigen::Vector3d p(10, -5, 100);
  EXPECT_NEAR((a.project(p)->x() + 0.5) / 2.0 - 0.5, b.project(p)->x(), 1e-9);  // pixel centres
  EXPECT_NEAR(std::atan(320 / k.fx_px), std::atan(160 / small.fx_px), 1e-12);
}

TEST(HeadGeometry, LooksAheadLevelAtZeroAndDownWithPositiveTilt) {
  const HeadGeometry h;
  const auto t0 = h.camera_in_robot(0, 0);
  EXPECT_TRUE(t0.linear().col(2).isApprox(Eigen::Vector3d::UnitX())) << "optical axis forward";
  EXPECT_TRUE(t0.linear().col(0).isApprox(-Eigen::Vector3d::UnitY())) << "image x to the right";
  const auto down = h.camera_in_robot(0, 30);
  EXPECT_LT(down.linear().col(2).z(), -0.49) << "tilt positive looks down";
  const auto left = h.camera_in_robot(30, 0);
  EXPECT_GT(left.linear().col(2).y(), 0.49) << "pan positive looks left";
}

TEST(HeadGeometry, FloorPointsRoundTripThroughPixelsForManyHeadPoses) {
  for (const bool distorted : {false, true}) {
    Intrinsics k;
    if (!distorted) k.k1 = k.k2 = 0;
    const CameraModel cam(k);
    const HeadGeometry h;
    for (double pan : {-40.0, 0.0, 25.0}) {
      for (double tilt : {20.0, 35.0, 50.0, 65.0}) {
        const auto t = h.camera_in_robot(pan, tilt);
        int seen = 0;
        for (double x = 5; x <= 120; x += 5) {
          for (double y = -60; y <= 60; y += 5) {
            const Eigen::Vector3d p(x, y, 0);
            const auto px = robot_to_pixel(cam, t, p);
            if (!px || px->x() < 0 || px->y() < 0 || px->x() > 639 || px->y() > 479) continue;
            ++seen;
            const auto back = pixel_to_plane(cam, t, *px);
            ASSERT_TRUE(back);
            EXPECT_NEAR((*back - p).norm(), 0.0, 1e-6) << "pan " << pan << " tilt " << tilt;
          }
        }
        EXPECT_GT(seen, 5) << "pan " << pan << " tilt " << tilt;
      }
    }
  }
}

TEST(HeadGeometry, TheImageCentreLooksAtTheTiltAngle) {
  Intrinsics k;
  k.k1 = k.k2 = 0;
  const CameraModel cam(k);
  HeadGeometry h;
  const auto t = h.camera_in_robot(0, 35);
  const auto p = pixel_to_plane(cam, t, {k.cx_px, k.cy_px});
  ASSERT_TRUE(p);
  const Eigen::Vector3d c = t.translation();
  EXPECT_NEAR(std::atan2(c.z(), p->x() - c.x()) * 180 / M_PI, 35.0, 1e-9);
  EXPECT_FALSE(pixel_to_plane(cam, h.camera_in_robot(0, 0), {k.cx_px, 10.0})) << "above the horizon";
}

TEST(Polar, BearingPositiveLeft) {
  EXPECT_NEAR(polar_of({10, 10, 0}).bearing_deg, 45, 1e-12);
  EXPECT_NEAR(polar_of({10, -10, 0}).bearing_deg, -45, 1e-12);
  EXPECT_NEAR(polar_of({30, 40, 7}).range_cm, 50, 1e-12);
}

}  // namespace
}  // namespace percept::camera
