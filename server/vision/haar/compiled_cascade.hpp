#pragma once
// CompiledCascade: a Cascade laid out for scanning one integral image: each
// stump carries its rectangles' corners as offsets from the window's
// top-left entry of the sum table, so a feature costs its table reads and
// nothing else (no feature lookup, no row arithmetic). Built for one table
// stride (IntegralImage::stride; a scan gives all its bands one); the
// decisions are Cascade's, value for value.

#include <array>
#include <cstdint>
#include <vector>

#include "vision/haar/cascade.hpp"
#include "vision/haar/integral_image.hpp"

namespace percept::vision {

class CompiledCascade {
 public:
  CompiledCascade(const Cascade& cascade, int stride);

  // Stages passed by the window at `origin` of `ii` (whose stride must be
  // this one's) whose norm factor is `norm` (not 0):
  // Cascade::stages_passed(ii, origin, norm).
  int stages_passed(const IntegralImage& ii, cv::Point origin, float norm) const;
  int stride() const { return stride_; }

 private:
  struct Rect {
    std::array<std::int32_t, 4> corner;  // top-left, top-right, bottom-left, bottom-right
    float weight;
  };
  struct Stump {
    std::array<Rect, 3> rects;
    int count;
    float threshold, left, right;
  };
  int stride_;
  std::vector<Stump> stumps_;
  std::vector<std::pair<std::size_t, float>> stage_end_threshold_;  // per stage: one past its last stump, threshold
};

}  // namespace percept::vision
