#include "vision/detector/posts.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#include <opencv2/imgproc.hpp>

#include "vision/detector/edge_regions.hpp"

namespace percept::vision {
namespace {

// 255 where `bgr` is a robot's body, else 0; its Cb plane in `cb`.
cv::Mat body_mask(const cv::Mat& bgr, cv::Mat& cb) {
  cv::Mat ycc, mask(bgr.size(), CV_8UC1);
  cv::cvtColor(bgr, ycc, cv::COLOR_BGR2YCrCb);
  cb.create(bgr.size(), CV_8UC1);
  for (int y = 0; y < bgr.rows; ++y) {
    const cv::Vec3b* p = ycc.ptr<cv::Vec3b>(y);
    std::uint8_t *m = mask.ptr<std::uint8_t>(y), *c = cb.ptr<std::uint8_t>(y);
    for (int x = 0; x < bgr.cols; ++x) {
      m[x] = body_pixel(p[x][0], p[x][1], p[x][2]) ? 255 : 0;
      c[x] = p[x][2];
    }
  }
  return mask;
}

}  // namespace

int bridge_posts(cv::Mat& dark, const cv::Mat& cb, int max_run) {
  CV_Assert(dark.type() == CV_8UC1 && cb.type() == CV_8UC1 && dark.size() == cb.size());
  int bridged = 0;
  for (int y = 0; y < dark.rows; ++y) {
    std::uint8_t* m = dark.ptr<std::uint8_t>(y);
    const std::uint8_t* c = cb.ptr<std::uint8_t>(y);
    const auto strong = [c](int at) { return std::abs(c[at] - 128) >= kMinColourChroma; };
    int x = 0;
    while (x < dark.cols && m[x] == 0) ++x;  // the row's first dark pixel
    while (x < dark.cols) {
      const int start = static_cast<int>(std::find(m + x, m + dark.cols, 0) - m);  // a gap's first pixel
      int end = start, coloured = 0;
      for (; end < dark.cols && m[end] == 0; ++end) coloured += strong(end);
      const int run = end - start;
      if (end < dark.cols && run <= max_run && 2 * coloured > run && !strong(start - 1) && !strong(end)) {
        std::fill(m + start, m + end, 255);
        bridged += run;
      }
      x = end;
    }
  }
  return bridged;
}

cv::Mat posts_painted(const cv::Mat& bgr_window) {
  cv::Mat cb;
  const cv::Mat before = body_mask(bgr_window, cb);
  cv::Mat after = before.clone();
  if (bridge_posts(after, cb, static_cast<int>(kMaxPostShare * bgr_window.cols)) == 0) return bgr_window;
  cv::Mat out = bgr_window.clone();
  for (int y = 0; y < out.rows; ++y) {
    const std::uint8_t *b = before.ptr<std::uint8_t>(y), *a = after.ptr<std::uint8_t>(y);
    cv::Vec3b* p = out.ptr<cv::Vec3b>(y);
    for (int x = 1; x < out.cols; ++x) {
      if (a[x] != b[x]) p[x] = p[x - 1];  // the body left of the gap, carried across it
    }
  }
  return out;
}

}  // namespace percept::vision
