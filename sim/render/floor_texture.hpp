#pragma once
// The carpet inside the walls as a texture: green with a woven, mottled
// variation; white lines (touch and goal lines, halfway line, centre circle
// and spot, defence areas) with wear; 0.5 cm per texel.

#include <cstdint>

#include <opencv2/core.hpp>

#include "world/world.hpp"

namespace percept::sim {

class FloorTexture {
 public:
  FloorTexture(const FieldSpec& field, std::uint64_t seed);
  // Linear reflectance (BGR) at a world floor point; outside the walls:
  // bare concrete.
  cv::Vec3f at(double x_cm, double y_cm) const;
  const cv::Mat& texture() const { return tex_; }

  static constexpr double kCmPerTexel = 0.5;

 private:
  cv::Mat tex_;  // CV_32FC3
  double x0_, y0_;
};

}  // namespace percept::sim
