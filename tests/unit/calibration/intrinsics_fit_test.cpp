// The camera's intrinsics from chessboard views rendered with known ones.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "calibration/intrinsics_fit.hpp"

namespace percept::calibration {
namespace {

// A 10x7-square board (9x6 inner corners) of 25 mm squares, seen by a pinhole
// camera with focal length f from pose (rvec, tvec): the board drawn flat,
// then warped by the homography the pose gives.
cv::Mat view(double f, const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  const int px_per_mm = 4, squares_x = 10, squares_y = 7, margin = 25;
  cv::Mat flat((squares_y * 25 + 2 * margin) * px_per_mm, (squares_x * 25 + 2 * margin) * px_per_mm, CV_8UC1, cv::Scalar(255));
  for (int r = 0; r < squares_y; ++r) {
    for (int c = 0; c < squares_x; ++c) {
      if ((r + c) % 2) continue;
      cv::rectangle(flat, cv::Rect((margin + c * 25) * px_per_mm, (margin + r * 25) * px_per_mm, 25 * px_per_mm, 25 * px_per_mm),
                    cv::Scalar(0), cv::FILLED);
    }
  }
  // Board mm (origin at the first inner corner) -> flat pixels, and -> image.
  const cv::Matx33d k(f, 0, 319.5, 0, f, 239.5, 0, 0, 1);
  cv::Matx33d r;
  cv::Rodrigues(rvec, r);
  const cv::Matx33d board_to_image = k * cv::Matx33d(r(0, 0), r(0, 1), tvec[0], r(1, 0), r(1, 1), tvec[1], r(2, 0), r(2, 1), tvec[2]);
  const double o = (margin + 25) * px_per_mm;
  const cv::Matx33d flat_to_board(1.0 / px_per_mm, 0, -o / px_per_mm, 0, 1.0 / px_per_mm, -o / px_per_mm, 0, 0, 1);
  cv::Mat out;
  cv::warpPerspective(flat, out, cv::Mat(board_to_image * flat_to_board), {640, 480}, cv::INTER_AREA, cv::BORDER_CONSTANT,
                      cv::Scalar(128));
  return out;
}

TEST(IntrinsicsFit, RecoversTheFocalLengthAndCentreOfRenderedViews) {
  const double f = 520;
  std::vector<cv::Mat> images;
  // Turned well out of the image plane and at several distances: the views
  // that tell focal length from distance.
  const std::vector<cv::Vec3d> turns{{0.5, 0.0, 0.0}, {-0.5, 0.3, 0.1}, {0.1, -0.55, -0.1}, {0.4, 0.45, 0.05}, {-0.3, -0.4, 0.2}};
  for (std::size_t i = 0; i < turns.size(); ++i) images.push_back(view(f, turns[i], {-100, -70, 380.0 + 60.0 * static_cast<double>(i % 3)}));
  images.emplace_back(480, 640, CV_8UC1, cv::Scalar(90));  // no board in it: left out
  const auto fit = fit_intrinsics(images, {9, 6}, 25);
  EXPECT_EQ(fit.used.size(), turns.size());
  EXPECT_NEAR(fit.intrinsics.fx_px, f, 0.01 * f);
  EXPECT_NEAR(fit.intrinsics.fy_px, f, 0.01 * f);
  EXPECT_NEAR(fit.intrinsics.cx_px, 319.5, 4);
  EXPECT_NEAR(fit.intrinsics.cy_px, 239.5, 4);
  EXPECT_NEAR(fit.intrinsics.k1, 0, 0.05);
  EXPECT_LT(fit.rms_px, 0.5);
  const std::string yaml = intrinsics_yaml(fit.intrinsics);
  EXPECT_EQ(yaml.rfind("camera:\n  fx_px: ", 0), 0u) << yaml;
}

TEST(IntrinsicsFit, TooFewBoardsAreRefused) {
  std::vector<cv::Mat> images{view(520, {0.3, 0, 0}, {-100, -70, 450}), cv::Mat(480, 640, CV_8UC1, cv::Scalar(0))};
  EXPECT_THROW(fit_intrinsics(images, {9, 6}, 25), std::runtime_error);
  EXPECT_THROW(fit_intrinsics(images, {1, 6}, 25), std::runtime_error);
}

}  // namespace
}  // namespace percept::calibration
