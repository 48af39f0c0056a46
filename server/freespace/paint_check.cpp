#include "freespace/paint_check.hpp"

#include <algorithm>
#include <cmath>

namespace percept::freespace {

PaintFit::PaintFit(const cv::Vec3f& carpet, const cv::Vec3f& paint) : c_(carpet), w_(paint - carpet) {
  const cv::Matx32f A(c_[0], w_[0], c_[1], w_[1], c_[2], w_[2]);
  const cv::Matx22f AtA = A.t() * A;
  pinv_ = std::fabs(cv::determinant(AtA)) > 1e-6 ? AtA.inv() * A.t() : cv::Matx23f::zeros();
}

float PaintFit::residual(const cv::Vec3b& p) const {
  const cv::Vec3f x(p[0], p[1], p[2]);
  const cv::Vec2f at = pinv_ * x;
  const float a = std::clamp(at[0], 0.5f, 1.5f), t = std::clamp(at[1], 0.f, 1.f);
  const cv::Vec3f r = x - a * c_ - t * w_;
  return std::fabs(r[0]) + std::fabs(r[1]) + std::fabs(r[2]);
}

double paint_outliers(const cv::Mat& cell, const PaintFit& fit, float cut, int step) {
  // residual() written out over the row, so the compiler keeps it in registers.
  const cv::Matx23f& p = fit.pinv();
  const cv::Vec3f c = fit.carpet(), w = fit.mix();
  std::size_t n = 0, out = 0;
  for (int y = 0; y < cell.rows; y += step) {
    const std::uint8_t* row = cell.ptr(y);
    for (int x = 0; x < cell.cols; x += step, ++n) {
      const float b = row[3 * x], g = row[3 * x + 1], r = row[3 * x + 2];
      const float a = std::min(1.5f, std::max(0.5f, p(0, 0) * b + p(0, 1) * g + p(0, 2) * r));
      const float t = std::min(1.f, std::max(0.f, p(1, 0) * b + p(1, 1) * g + p(1, 2) * r));
      const float e = std::fabs(b - a * c[0] - t * w[0]) + std::fabs(g - a * c[1] - t * w[1]) + std::fabs(r - a * c[2] - t * w[2]);
      out += e > cut;
    }
  }
  return n ? static_cast<double>(out) / static_cast<double>(n) : 0.0;
}

}  // namespace percept::freespace
