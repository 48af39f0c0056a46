#pragma once
// Box refinement for objects that stand out in their model's channel (the
// ball in Cr): the grouped window's box is the mean of neighbouring
// windows, a few pixels off and a scale step too small or large, which for
// a small ball is the difference between IoU 0.45 and 0.8. The object's own
// pixels give its box exactly: Otsu's threshold over the window splits it
// into object and background, and the bright part at the window's centre
// is the object.

#include <optional>
#include <string>

#include <opencv2/core.hpp>

namespace percept::vision {

enum class Refine { kNone, kBlob };
Refine parse_refine(const std::string& name);  // none | blob; throws std::invalid_argument

// The box of the bright connected region of `channel` (8-bit) inside
// `window` that holds the window's centre, or else the largest such region
// overlapping `box`; nullopt when there is none or it is implausible (the
// bright part is under 30 grey levels above the rest, or its box overlaps
// `box` by IoU under 0.3).
std::optional<cv::Rect> refine_blob(const cv::Mat& channel, const cv::Rect& window, const cv::Rect& box);

}  // namespace percept::vision
