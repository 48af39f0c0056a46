#include "vision/haar/compiled_cascade.hpp"

namespace percept::vision {

CompiledCascade::CompiledCascade(const Cascade& c, int stride) : stride_(stride) {
  for (const Stage& st : c.stages) {
    for (const vision::Stump& s : st.stumps) {
      const HaarFeature& f = c.features[static_cast<std::size_t>(s.feature)];
      Stump out{};
      out.count = f.count;
      out.threshold = s.threshold;
      out.left = s.left;
      out.right = s.right;
      for (int i = 0; i < f.count; ++i) {
        const cv::Rect& r = f.rects[static_cast<std::size_t>(i)].rect;
        const std::int32_t top = r.y * stride, bottom = (r.y + r.height) * stride;
        out.rects[static_cast<std::size_t>(i)] = {{top + r.x, top + r.x + r.width, bottom + r.x, bottom + r.x + r.width},
                                                  f.rects[static_cast<std::size_t>(i)].weight};
      }
      stumps_.push_back(out);
    }
    stage_end_threshold_.emplace_back(stumps_.size(), st.threshold);
  }
}

int CompiledCascade::stages_passed(const IntegralImage& ii, cv::Point o, float norm) const {
  CV_DbgAssert(ii.stride() == stride_);
  const std::int32_t* base = ii.sum_row(o.y) + o.x;
  std::size_t k = 0;
  int passed = 0;
  for (const auto& [end, threshold] : stage_end_threshold_) {
    double sum = 0;
    for (; k < end; ++k) {
      const Stump& s = stumps_[k];
      // (bottom-right - bottom-left) - (top-right - top-left): no step leaves int32.
      const auto rect_sum = [base](const Rect& r) {
        return static_cast<float>((base[r.corner[3]] - base[r.corner[2]]) - (base[r.corner[1]] - base[r.corner[0]]));
      };
      // Haar features have two rectangles or three (a missing one weighs 0): no loop.
      float v = s.rects[0].weight * rect_sum(s.rects[0]) + s.rects[1].weight * rect_sum(s.rects[1]);
      if (s.count == 3) v += s.rects[2].weight * rect_sum(s.rects[2]);
      sum += v * norm < s.threshold ? s.left : s.right;
    }
    if (sum < threshold) return passed;
    ++passed;
  }
  return passed;
}

}  // namespace percept::vision
