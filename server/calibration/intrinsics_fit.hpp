#pragma once
// The camera's intrinsics from chessboard images (OpenCV's
// findChessboardCorners and calibrateCamera), in our model: focal lengths,
// principal point and two radial terms (tangential terms and k3 held at 0).

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "camera/camera_model.hpp"

namespace percept::calibration {

struct IntrinsicsFit {
  camera::Intrinsics intrinsics;
  double rms_px = 0;               // reprojection error over every corner
  std::vector<double> view_rms_px; // per image the board was found in
  std::vector<std::size_t> used;   // indices of those images
};

// `inner_corners`: the board's inner corners (columns x rows), `square_mm`
// its square size. Throws std::runtime_error when fewer than 3 images show
// the whole board, or the images differ in size.
IntrinsicsFit fit_intrinsics(const std::vector<cv::Mat>& images, cv::Size inner_corners, double square_mm);

// The camera.* settings (which are at 640x480: scaled from the images'
// size) as a YAML section for perceptd --config.
std::string intrinsics_yaml(const camera::Intrinsics& k);

}  // namespace percept::calibration
