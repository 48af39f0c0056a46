#pragma once
// Multi-scale scan of a cascade over an image, as cv::CascadeClassifier
// does it (an image pyramid, every second pixel up to scale 2, every pixel
// beyond), then overlapping hits grouped (cv::groupRectangles).

#include <vector>

#include <opencv2/core.hpp>

#include "vision/haar/cascade.hpp"

namespace percept::vision {

struct ScanOptions {
  double scale_factor = 1.2;
  cv::Size min_size{0, 0};  // 0: the window
  cv::Size max_size{0, 0};  // 0: the image
  int min_neighbors = 2;    // 0: every accepted window, ungrouped
};

struct ScanStats {
  long windows = 0;
  long flat = 0;
  std::vector<long> rejected_at;  // per stage
};

std::vector<cv::Rect> scan(const Cascade& cascade, const cv::Mat& gray, const ScanOptions& options,
                           ScanStats* stats = nullptr);

}  // namespace percept::vision
