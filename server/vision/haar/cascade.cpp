#include "vision/haar/cascade.hpp"

namespace percept::vision {

float Cascade::feature_value(int feature, const IntegralImage& ii, cv::Point o, float norm) const {
  const HaarFeature& f = features[static_cast<std::size_t>(feature)];
  float v = 0;
  for (int i = 0; i < f.count; ++i) {
    const auto& wr = f.rects[static_cast<std::size_t>(i)];
    v += wr.weight * static_cast<float>(ii.sum(wr.rect + o));
  }
  return v * norm;
}

int Cascade::stages_passed(const IntegralImage& ii, cv::Point o, float norm) const {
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
