#pragma once
// The sums one pass over a cell gives (seed 001, eq. 1 and 12), on the
// image's bytes as they are (a BGR image's three channels alike, so colour
// counts and no conversion is paid):
//  - sad: the paper's sum of absolute differences against the template;
//  - floor_sad: the distance of each byte from the floor's box [lo, hi]
//    instead (between the carpet and the lines' paint: lines, worn or
//    blurred into the carpet, are floor);
//  - outliers: bytes whose floor difference exceeds `cut`, so that a small
//    object (a far ball covers 2 % of a cell) is not lost in the carpet's
//    texture, which every byte's difference has a little of;
//  - carpet_outliers: bytes whose difference from the carpet alone exceeds
//    `cut` (a line, or something of a colour between carpet and paint);
//  - intensity: the sum of the cell's bytes, eq. 12's difference against a
//    zero template.

#include <cstdint>

#include <opencv2/core.hpp>

namespace percept::freespace {

struct CellSums {
  std::uint64_t sad = 0, floor_sad = 0, outliers = 0, carpet_outliers = 0, intensity = 0;
};

// `cell`, `templ`, `lo` and `hi` are 8-bit, of one size and channel count
// (`cell` may be a view into a larger image), lo <= hi. SSE2 where the
// build has it, else plain C++.
CellSums cell_sums(const cv::Mat& cell, const cv::Mat& templ, const cv::Mat& lo, const cv::Mat& hi, std::uint8_t cut);

// The same, a byte at a time: the reference the tests and the benchmark
// hold the fast one to.
CellSums cell_sums_reference(const cv::Mat& cell, const cv::Mat& templ, const cv::Mat& lo, const cv::Mat& hi,
                             std::uint8_t cut);

}  // namespace percept::freespace
