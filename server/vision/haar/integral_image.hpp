#pragma once
// IntegralImage: sums and squared sums of a single-channel 8-bit image over
// any upright rectangle in constant time (both by one AVX2 pass of our own
// where the processor has it; else the sums by cv::integral and the
// squared sums, which it has only in floating point, by a vectorised pass
// of our own).

#include <cstddef>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace percept::vision {

class IntegralImage {
 public:
  IntegralImage() = default;
  explicit IntegralImage(const cv::Mat& gray8, int stride = 0) { assign(gray8, stride); }
  // Recomputes both tables for another image, reusing their memory (a scan
  // builds one per band of every scale). `stride`: the length of the
  // tables' rows, at least cols + 1 (0: cols + 1); a scan gives all its
  // bands the widest band's, so one CompiledCascade serves them all.
  void assign(const cv::Mat& gray8, int stride = 0);

  // Sum of the pixels in r (r must lie inside the image).
  std::int64_t sum(const cv::Rect& r) const {
    const std::int32_t* top = sum_.data() + static_cast<std::ptrdiff_t>(r.y) * stride_;
    const std::int32_t* bottom = top + static_cast<std::ptrdiff_t>(r.height) * stride_;
    return static_cast<std::int64_t>(bottom[r.x + r.width]) - bottom[r.x] - top[r.x + r.width] + top[r.x];
  }
  // Exact while the rectangle's true sum of squares fits in 32 bits (any
  // rectangle of up to 66 000 pixels): the table wraps modulo 2^32 and the
  // differences come back right, as in OpenCV's own cascade evaluator.
  double squared_sum(const cv::Rect& r) const {
    const std::uint32_t* top = sqsum_.data() + static_cast<std::ptrdiff_t>(r.y) * stride_;
    const std::uint32_t* bottom = top + static_cast<std::ptrdiff_t>(r.height) * stride_;
    return static_cast<double>(static_cast<std::uint32_t>(bottom[r.x + r.width] - bottom[r.x] - top[r.x + r.width] + top[r.x]));
  }
  // Row y of the tables (0..rows), for passes along a row.
  const std::int32_t* sum_row(int y) const { return sum_.data() + static_cast<std::ptrdiff_t>(y) * stride_; }
  const std::uint32_t* squared_sum_row(int y) const { return sqsum_.data() + static_cast<std::ptrdiff_t>(y) * stride_; }
  // Standard deviation of the pixels in r (0 for a flat patch).
  double stddev(const cv::Rect& r) const;

  cv::Size size() const { return {cols_, rows_}; }
  // Entries after the tables' last row that may be read (not used): an
  // evaluator of several windows at once reads past the last one's row.
  static constexpr int kSlack = 32;
  int stride() const { return stride_; }

 private:
  int stride_ = 1, cols_ = 0, rows_ = 0;  // the tables are (rows + 1) x stride, stride >= cols + 1
  std::vector<std::int32_t> sum_;
  std::vector<std::uint32_t> sqsum_;  // sums of squares, modulo 2^32
};

}  // namespace percept::vision
