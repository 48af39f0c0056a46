#include "calibration/intrinsics_fit.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace percept::calibration {

namespace {

std::vector<cv::Point3f> board_points(cv::Size corners, double square_mm) {
  std::vector<cv::Point3f> out;
  for (int r = 0; r < corners.height; ++r) {
    for (int c = 0; c < corners.width; ++c) {
      out.emplace_back(static_cast<float>(c * square_mm), static_cast<float>(r * square_mm), 0.0f);
    }
  }
  return out;
}

}  // namespace

IntrinsicsFit fit_intrinsics(const std::vector<cv::Mat>& images, cv::Size corners, double square_mm) {
  if (corners.width < 2 || corners.height < 2 || !(square_mm > 0)) {
    throw std::runtime_error("the board needs at least 2x2 inner corners and a positive square size");
  }
  IntrinsicsFit fit;
  std::vector<std::vector<cv::Point2f>> image_points;
  cv::Size size;
  for (std::size_t i = 0; i < images.size(); ++i) {
    if (images[i].empty()) continue;
    if (size.area() == 0) size = images[i].size();
    if (images[i].size() != size) throw std::runtime_error("the images differ in size");
    cv::Mat grey;
    if (images[i].channels() == 1) grey = images[i];
    else cv::cvtColor(images[i], grey, cv::COLOR_BGR2GRAY);
    std::vector<cv::Point2f> found;
    if (!cv::findChessboardCorners(grey, corners, found, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) continue;
    cv::cornerSubPix(grey, found, {5, 5}, {-1, -1}, {cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.01});
    image_points.push_back(std::move(found));
    fit.used.push_back(i);
  }
  if (image_points.size() < 3) {
    throw std::runtime_error(fmt::format("the whole board is found in {} image(s); at least 3 are needed", image_points.size()));
  }
  const std::vector<std::vector<cv::Point3f>> object_points(image_points.size(), board_points(corners, square_mm));
  cv::Mat k, dist;
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat std_intr, std_extr, per_view;
  fit.rms_px = cv::calibrateCamera(object_points, image_points, size, k, dist, rvecs, tvecs, std_intr, std_extr, per_view,
                                   cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_FIX_K3);
  for (int i = 0; i < per_view.rows; ++i) fit.view_rms_px.push_back(per_view.at<double>(i));
  auto& out = fit.intrinsics;
  out.width_px = size.width;
  out.height_px = size.height;
  out.fx_px = k.at<double>(0, 0);
  out.fy_px = k.at<double>(1, 1);
  out.cx_px = k.at<double>(0, 2);
  out.cy_px = k.at<double>(1, 2);
  out.k1 = dist.at<double>(0);
  out.k2 = dist.at<double>(1);
  return fit;
}

std::string intrinsics_yaml(const camera::Intrinsics& fitted) {
  const camera::Intrinsics k = fitted.resized(640, 480);  // the camera.* settings are at 640x480
  return fmt::format("camera:\n  fx_px: {:.3f}\n  fy_px: {:.3f}\n  cx_px: {:.3f}\n  cy_px: {:.3f}\n  k1: {:.6f}\n  k2: {:.6f}\n",
                     k.fx_px, k.fy_px, k.cx_px, k.cy_px, k.k1, k.k2);
}

}  // namespace percept::calibration
