#pragma once
// The sums one pass over a cell gives (seed 001, eq. 1 and 12), on the
// image's BGR bytes as they are (the three channels alike, so colour counts
// and no conversion is paid), over every `row_step`-th row:
//  - sad: the paper's sum of absolute differences against the template;
//  - floor_sad: each byte's distance from the floor's box instead, the
//    bytes between the template's and the lines' paint colour counting as
//    no difference (lines, worn or blurred into the carpet, are floor);
//  - outliers: bytes whose floor distance exceeds `cut`, so that a small
//    object (a far ball covers 2 % of a cell) is not lost in the carpet's
//    texture, which every byte's difference has a little of;
//  - carpet_outliers: bytes whose difference from the template alone
//    exceeds `cut` (a line, or something of a colour between carpet and paint);
//  - intensity: the sum of the cell's bytes, eq. 12's difference against a
//    zero template;
//  - bytes: how many bytes were summed.

#include <cstdint>
#include <optional>

#include <opencv2/core.hpp>

namespace percept::freespace {

struct CellSums {
  std::uint64_t sad = 0, floor_sad = 0, outliers = 0, carpet_outliers = 0, intensity = 0, bytes = 0;
};

// `cell` and `templ`: CV_8UC3 of one size (`cell` may be a view into a
// larger image). Without paint the floor's box is the template itself.
// SSE2 where the build has it, else plain C++.
CellSums cell_sums(const cv::Mat& cell, const cv::Mat& templ, const std::optional<cv::Vec3b>& paint, std::uint8_t cut,
                   int row_step = 1);

// The same, a byte at a time: the reference the tests and the benchmark
// hold the fast one to.
CellSums cell_sums_reference(const cv::Mat& cell, const cv::Mat& templ, const std::optional<cv::Vec3b>& paint,
                             std::uint8_t cut, int row_step = 1);

}  // namespace percept::freespace
