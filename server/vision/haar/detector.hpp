#pragma once
// Multi-scale scan of a cascade over an image, as cv::CascadeClassifier
// does it (an image pyramid, every second pixel up to scale 2, every pixel
// beyond), then overlapping hits grouped (cv::groupRectangles).
//
// Two additions: windows smaller than the cascade's (min_size below the
// window) are searched on an upsampled image, and `rows`, when set, limits
// each window size to bands of rows (the ground prior), so only those bands
// are resized and scanned; `outside` lets windows reach past the image edge
// (top rows then count from minus the reach; such windows are returned
// unclipped: crop them with crop_with_border).

#include <functional>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/haar/cascade.hpp"

namespace percept::vision {

struct ScanOptions {
  double scale_factor = 1.2;
  cv::Size min_size{0, 0};  // 0: the window
  cv::Size max_size{0, 0};  // 0: the image
  int min_neighbors = 2;    // 0: every accepted window, ungrouped
  // Share of a window that may lie outside the image (its pixels repeat the
  // border), for objects cut by the image edge; 0: windows inside only.
  double outside = 0;
  // Window top rows [first, last] to search for a window of this height
  // (original pixels); empty function: every row.
  std::function<std::vector<std::pair<int, int>>(double window_px)> rows;
};

struct ScanStats {
  long windows = 0;
  long flat = 0;
  std::vector<long> rejected_at;  // per stage
  long band_pixels = 0;           // resized band pixels scanned (all scales)
  // Where the time went (ms): resizing and padding the bands, building
  // their integral tables, testing the windows.
  double resize_ms = 0, integral_ms = 0, windows_ms = 0;
};

std::vector<cv::Rect> scan(const Cascade& cascade, const cv::Mat& gray, const ScanOptions& options,
                           ScanStats* stats = nullptr);

// Groups neighbouring windows (cv::groupRectangles' rule, eps 0.2: corners
// within a fifth of the mean size) and returns each group's mean window,
// for groups of at least `min_count` windows (`counts`, if given, gets each
// group's size).
std::vector<cv::Rect> group_windows(const std::vector<cv::Rect>& windows, int min_count, std::vector<int>* counts = nullptr);

}  // namespace percept::vision
