#include "vision/haar/area_resize.hpp"

#include <opencv2/imgproc.hpp>

#include "vision/haar/cascade_trainer.hpp"

namespace percept::vision {

void area_resize(const cv::Mat& src, cv::Mat& dst, cv::Size size) {
  cv::Mat from = src;
  for (;;) {
    // Each way on its own (factors 2 and 1 are whole too: the fast path).
    const bool across = from.cols >= 2 * size.width, down = from.rows >= 2 * size.height;
    if (!across && !down) break;
    const cv::Rect even(0, 0, across ? from.cols & ~1 : from.cols, down ? from.rows & ~1 : from.rows);
    cv::Mat half;  // a new buffer: `from` may be the previous one
    cv::resize(from(even), half, {across ? even.width / 2 : even.width, down ? even.height / 2 : even.height}, 0, 0, cv::INTER_AREA);
    from = half;
  }
  if (from.size() == size) {
    from.copyTo(dst);
  } else {
    cv::resize(from, dst, size, 0, 0, cv::INTER_LINEAR);
  }
}

cv::Mat shrunk_window(const cv::Mat& image, const cv::Rect& r, cv::Size reader) {
  int halvings = 0;
  // As area_resize halves, less its last halving: the part stays at least
  // twice the reader, so area_resize's halvings of it are as of the window.
  for (int w = r.width, h = r.height; w >= 4 * reader.width && h >= 4 * reader.height; w /= 2, h /= 2) ++halvings;
  const cv::Rect inside = r & cv::Rect({0, 0}, image.size());
  if (halvings == 0 || inside.empty()) return window_pixels(image, r);
  const int f = 1 << halvings;
  cv::Mat part;
  area_resize(image(inside), part, {std::max(1, inside.width / f), std::max(1, inside.height / f)});
  const int top = (inside.y - r.y) / f, left = (inside.x - r.x) / f;
  const int bottom = std::max(0, r.height / f - top - part.rows), right = std::max(0, r.width / f - left - part.cols);
  if (top == 0 && left == 0 && bottom == 0 && right == 0) return part;
  cv::Mat out;
  cv::copyMakeBorder(part, out, top, bottom, left, right, cv::BORDER_REPLICATE);
  return out;
}

}  // namespace percept::vision
