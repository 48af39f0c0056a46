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
  // `vectorise`: let stages_passed_block use AVX2 where it can (false: the
  // one-by-one path everywhere, for comparing the two).
  CompiledCascade(const Cascade& cascade, int stride, bool vectorise = true);

  // Stages passed by the window at `origin` of `ii` (whose stride must be
  // this one's) whose norm factor is `norm` (not 0):
  // Cascade::stages_passed(ii, origin, norm).
  int stages_passed(const IntegralImage& ii, cv::Point origin, float norm) const;

  // Up to kBlock windows of one row at once: those at (origin.x + step * j,
  // origin.y) for j < count, step 1 or 2 (a scan's). passed[j] is what
  // Cascade::stages_passed gives that window: -1 if flat, else the stages
  // it passed. Where the processor has AVX2 the windows go through the
  // norm factor and the stages in lockstep, one lane each, until every
  // one is rejected (eight lanes with one alive still cost less than one
  // window alone: 2.91 against 3.45 ms per frame when lanes went one by
  // one below four alive). Every lane does the scalar arithmetic in the
  // scalar order, so the decisions are the same. The tables may be read up
  // to IntegralImage::kSlack entries past a window's row.
  static constexpr int kBlock = 8;
  void stages_passed_block(const IntegralImage& ii, cv::Point origin, int step, int count, int* passed) const;

  int stride() const { return stride_; }
  // Whether stages_passed_block takes the AVX2 path (avx2_enabled,
  // cpu_features.hpp, and the window's sums of squares fit 31 bits).
  bool vectorised() const { return vectorised_; }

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
  void block_one_by_one(const IntegralImage& ii, cv::Point origin, int step, int count, int* passed) const;
  template <int Step>
  void block_lockstep(const IntegralImage& ii, cv::Point origin, int count, int* passed) const;

  int stride_;
  bool vectorised_ = false;
  // The norm factor's rectangle (the window less a pixel each side): its
  // corners as offsets like a stump's, and its area.
  std::array<std::int32_t, 4> inner_{};
  double inner_area_ = 0;
  std::vector<Stump> stumps_;
  std::vector<std::pair<std::size_t, float>> stage_end_threshold_;  // per stage: one past its last stump, threshold
};

}  // namespace percept::vision
