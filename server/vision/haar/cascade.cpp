#include "vision/haar/cascade.hpp"

#include <cmath>

namespace percept::vision {

float Cascade::norm_factor(const IntegralImage& ii, cv::Point o) const {
  const cv::Rect r(o.x + 1, o.y + 1, window.width - 2, window.height - 2);
  const double area = r.area();
  const double s = static_cast<double>(ii.sum(r));
  const double nf = area * ii.squared_sum(r) - s * s;
  if (nf <= 0) return 0;
  // Most windows on a carpet are flat: reject them without the square root
  // when clearly so (the exact test below is OpenCV's, in float).
  if (nf < 99.0 * area * area) return 0;
  const float f = static_cast<float>(1.0 / std::sqrt(nf));
  return area * f < 1e-1 ? f : 0.0f;  // OpenCV: contrast above 10 grey levels, else rejected
}

float Cascade::feature_value(int feature, const IntegralImage& ii, cv::Point o, float norm) const {
  const HaarFeature& f = features[static_cast<std::size_t>(feature)];
  float v = 0;
  for (int i = 0; i < f.count; ++i) {
    const auto& wr = f.rects[static_cast<std::size_t>(i)];
    v += wr.weight * static_cast<float>(ii.sum(wr.rect + o));
  }
  return v * norm;
}

int Cascade::stages_passed(const IntegralImage& ii, cv::Point o) const {
  const float norm = norm_factor(ii, o);
  if (norm == 0) return -1;
  int passed = 0;
  for (const Stage& st : stages) {
    double sum = 0;
    for (const Stump& s : st.stumps) sum += feature_value(s.feature, ii, o, norm) < s.threshold ? s.left : s.right;
    if (sum < st.threshold) return passed;
    ++passed;
  }
  return passed;
}

}  // namespace percept::vision
