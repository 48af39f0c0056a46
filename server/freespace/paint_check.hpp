#pragma once
// The paint check: a cell whose bytes all lie between the carpet and the
// lines' paint, channel by channel, but not all near the carpet, holds a
// line — or something whose colour happens to fall in that box (a grey
// obstacle, a wall). Each pixel is fitted as a*C + t*(P - C), the carpet's
// colour C at brightness a in [0.5, 1.5] (the carpet's texture and shadows
// vary it) mixed with the paint P by t in [0, 1] (worn or blurred line
// edges); what a pixel of a line leaves is noise. A grey wall, which is
// what worn paint looks like, fits too (docs/free-space.md).

#include <opencv2/core.hpp>

namespace percept::freespace {

class PaintFit {
 public:
  // Colours as B, G, R byte values.
  PaintFit(const cv::Vec3f& carpet, const cv::Vec3f& paint);
  // Sum over channels of what a*C + t*(P - C) leaves of the pixel, with a
  // and t clamped to their ranges.
  float residual(const cv::Vec3b& pixel) const;
  const cv::Matx23f& pinv() const { return pinv_; }
  const cv::Vec3f& carpet() const { return c_; }
  const cv::Vec3f& mix() const { return w_; }  // paint - carpet

 private:
  cv::Vec3f c_, w_;
  cv::Matx23f pinv_;
};

// Share of the cell's pixels (every `step`-th in x and y) whose residual
// exceeds `cut`.
double paint_outliers(const cv::Mat& cell, const PaintFit& fit, float cut, int step = 3);

}  // namespace percept::freespace
