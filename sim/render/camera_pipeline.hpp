#pragma once
// From scene radiance to the image the camera delivers, and the ground truth
// of a rendered frame.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "render/renderer.hpp"

namespace percept::sim {

// Illumination model (docs/simulator.md): the camera's auto-gain makes up
// part of a darker scene, so brightness still grows with lux while gain,
// and with it the noise, falls; dimmer lamps are warmer.
struct Exposure {
  double gain;         // analogue gain
  double scale;        // radiance -> signal, 0..1
  double red, blue;    // white-balance error of the lamps' colour
};
Exposure exposure_for(double lux);

cv::Mat develop(cv::Mat& radiance, const Scene& scene, const RenderedFrame& frame, const camera::CameraModel& cam,
                const Eigen::Isometry3d& w_T_c, const cv::Mat& vignette, const RenderOptions& opt,
                std::uint64_t seed);

std::vector<ObjectTruth> ground_truth(const World& world, const Scene& scene, const camera::CameraModel& cam,
                                      const Eigen::Isometry3d& w_T_c, const cv::Mat& ids, const cv::Mat& marker);

}  // namespace percept::sim
