#pragma once
// Cascade: a rejection cascade of boosted decision-stump stages over
// Haar-like features, evaluated exactly as OpenCV 4.6's CascadeClassifier
// evaluates the same cascade file (cascade_xml.hpp), so that our detector
// and cv::CascadeClassifier make the same decision for every window:
//
// - the window's contrast is its standard deviation over the window shrunk
//   by one pixel on each side; a window whose contrast is 10 grey levels or
//   less is rejected outright (OpenCV's flat-window rule);
// - a feature's value is its weighted rectangle sum divided by
//   (contrast x that area), in single precision;
// - a stump adds `left` if the value is below its threshold, else `right`;
// - a stage passes when its sum reaches the stage threshold.

#include <cmath>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/haar/haar_feature.hpp"

namespace percept::vision {

struct Stump {
  int feature = 0;  // index into Cascade::features
  float threshold = 0;
  float left = 0;   // value < threshold
  float right = 0;  // value >= threshold
};

struct Stage {
  std::vector<Stump> stumps;
  float threshold = 0;
};

struct Cascade {
  cv::Size window{20, 20};
  std::vector<HaarFeature> features;
  std::vector<Stage> stages;

  // The factor a raw feature value is multiplied by at this window, or 0
  // if OpenCV would reject the window as flat. Inline: a scan calls it for
  // every window, and most windows on a carpet are flat.
  float norm_factor(const IntegralImage& ii, cv::Point origin) const {
    const cv::Rect r(origin.x + 1, origin.y + 1, window.width - 2, window.height - 2);
    return norm_factor_of(r.area(), static_cast<double>(ii.sum(r)), ii.squared_sum(r));
  }
  // The same from the inner rectangle's area, pixel sum and sum of squares
  // (whole numbers), for evaluators that read the tables themselves.
  static float norm_factor_of(double area, double sum, double squared_sum) {
    const double nf = area * squared_sum - sum * sum;
    // Clearly flat: rejected without the square root (the exact test,
    // OpenCV's in float, is below).
    if (nf < 99.0 * area * area) return 0;
    const float f = static_cast<float>(1.0 / std::sqrt(nf));
    return area * f < 1e-1 ? f : 0.0f;  // OpenCV: contrast above 10 grey levels, else rejected
  }
  // Normalised feature value.
  float feature_value(int feature, const IntegralImage& ii, cv::Point origin, float norm) const;
  // Number of stages passed (== stages.size() when the window is accepted);
  // -1 for a flat window.
  int stages_passed(const IntegralImage& ii, cv::Point origin) const {
    const float norm = norm_factor(ii, origin);
    return norm == 0 ? -1 : stages_passed(ii, origin, norm);
  }
  // The same for a window whose norm factor is known (and not 0).
  int stages_passed(const IntegralImage& ii, cv::Point origin, float norm) const;
  bool accepts(const IntegralImage& ii, cv::Point origin) const {
    return stages_passed(ii, origin) == static_cast<int>(stages.size());
  }
};

}  // namespace percept::vision
