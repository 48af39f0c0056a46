#include "vision/haar/detector.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

namespace percept::vision {

std::vector<cv::Rect> scan(const Cascade& c, const cv::Mat& gray, const ScanOptions& o, ScanStats* stats) {
  std::vector<cv::Rect> hits;
  if (stats) stats->rejected_at.assign(c.stages.size(), 0);
  const cv::Size min = o.min_size.width > 0 ? o.min_size : c.window;
  const cv::Size max = o.max_size.width > 0 ? o.max_size : gray.size();
  cv::Mat scaled;
  for (double s = 1.0;; s *= o.scale_factor) {
    const cv::Size win(static_cast<int>(std::lround(c.window.width * s)), static_cast<int>(std::lround(c.window.height * s)));
    if (win.width > max.width || win.height > max.height || win.width > gray.cols || win.height > gray.rows) break;
    if (win.width < min.width || win.height < min.height) continue;
    const cv::Size sz(static_cast<int>(std::lround(gray.cols / s)), static_cast<int>(std::lround(gray.rows / s)));
    if (sz.width < c.window.width || sz.height < c.window.height) break;
    cv::resize(gray, scaled, sz, 0, 0, cv::INTER_LINEAR);
    const IntegralImage ii(scaled);
    const int step = s > 2.0 ? 1 : 2;
    for (int y = 0; y + c.window.height <= sz.height; y += step) {
      for (int x = 0; x + c.window.width <= sz.width; x += step) {
        const int passed = c.stages_passed(ii, {x, y});
        if (stats) {
          ++stats->windows;
          if (passed < 0) {
            ++stats->flat;
          } else if (passed < static_cast<int>(c.stages.size())) {
            ++stats->rejected_at[static_cast<std::size_t>(passed)];
          }
        }
        if (passed == static_cast<int>(c.stages.size())) {
          hits.push_back(cv::Rect(static_cast<int>(std::lround(x * s)), static_cast<int>(std::lround(y * s)), win.width,
                                  win.height) & cv::Rect(0, 0, gray.cols, gray.rows));  // rounding may pass the border
        }
      }
    }
  }
  if (o.min_neighbors > 0) cv::groupRectangles(hits, o.min_neighbors, 0.2);
  return hits;
}

}  // namespace percept::vision
