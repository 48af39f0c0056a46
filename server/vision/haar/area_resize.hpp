#pragma once
// Shrinking by area averaging at a cost that follows the result's size
// rather than the source's. OpenCV's area resize (cv::INTER_AREA) is fast
// for an exact halving only: any other factor takes a general path many
// times slower per source pixel (a 400 px window shrunk straight to 36 px
// cost 0.35 ms, 99 px to 96 px 0.08 ms). So the source is halved by area
// averaging (each way) while it is at least twice the size wanted, and the last step,
// by a factor under 2, is bilinear: each result pixel then blends the 2x2
// pixels nearest it, nearly what averaging them by area would give.

#include <opencv2/core.hpp>

namespace percept::vision {

// `dst` = `src` resized to `size`: halved (area averaging, dropping an odd
// last row or column) across while at least twice as wide as `size`, and
// down while twice as high, then bilinear. Enlarging is bilinear too.
void area_resize(const cv::Mat& src, cv::Mat& dst, cv::Size size);

// The pixels of window `r` of `image` (the border repeated where `r`
// passes it) for a reader that shrinks them to `reader` by area_resize:
// the part inside the image is halved as area_resize would halve the whole
// window, leaving it at least twice `reader`, and only then padded, so a
// large window past the image edge is neither copied nor padded at full
// size. The reader gets the same pixels up to a row or column at the
// border, at a fraction of the cost.
cv::Mat shrunk_window(const cv::Mat& image, const cv::Rect& r, cv::Size reader);

}  // namespace percept::vision
