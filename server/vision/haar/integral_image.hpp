#pragma once
// IntegralImage: sums and squared sums of a single-channel 8-bit image over
// any upright rectangle in constant time (one pass building both tables).

#include <cstdint>

#include <opencv2/core.hpp>

namespace percept::vision {

class IntegralImage {
 public:
  IntegralImage() = default;
  explicit IntegralImage(const cv::Mat& gray8);

  // Sum of the pixels in r (r must lie inside the image).
  std::int64_t sum(const cv::Rect& r) const {
    const auto* top = sum_.ptr<std::int32_t>(r.y);
    const auto* bottom = sum_.ptr<std::int32_t>(r.y + r.height);
    return static_cast<std::int64_t>(bottom[r.x + r.width]) - bottom[r.x] - top[r.x + r.width] + top[r.x];
  }
  // Exact while the rectangle's true sum of squares fits in 32 bits (any
  // rectangle of up to 66 000 pixels): the table wraps modulo 2^32 and the
  // differences come back right, as in OpenCV's own cascade evaluator.
  double squared_sum(const cv::Rect& r) const {
    const auto* top = sqsum_.ptr<std::uint32_t>(r.y);
    const auto* bottom = sqsum_.ptr<std::uint32_t>(r.y + r.height);
    return static_cast<double>(static_cast<std::uint32_t>(bottom[r.x + r.width] - bottom[r.x] - top[r.x + r.width] + top[r.x]));
  }
  // Standard deviation of the pixels in r (0 for a flat patch).
  double stddev(const cv::Rect& r) const;

  cv::Size size() const { return {sum_.cols - 1, sum_.rows - 1}; }

 private:
  cv::Mat sum_;    // CV_32S, (rows+1) x (cols+1)
  cv::Mat sqsum_;  // CV_32S holding uint32 sums of squares, modulo 2^32
};

}  // namespace percept::vision
