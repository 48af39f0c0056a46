#pragma once
// The sums one pass over a cell gives (seed 001, eq. 1 and 12), on the
// image's bytes as they are (a BGR image's three channels alike, so colour
// counts and no conversion is paid):
//  - sad: the paper's sum of absolute differences against the template;
//  - floor_sad: the same where each byte may match the carpet's template or
//    the lines' paint, whichever is nearer (lines are floor);
//  - outliers: bytes whose nearer difference exceeds `cut`, so that a small
//    object (a far ball covers 2 % of a cell) is not lost in the carpet's
//    texture, which every byte's difference has a little of;
//  - intensity: the sum of the cell's bytes, eq. 12's difference against a
//    zero template.

#include <cstdint>

#include <opencv2/core.hpp>

namespace percept::freespace {

struct CellSums {
  std::uint64_t sad = 0, floor_sad = 0, outliers = 0, intensity = 0;
};

// `cell`, `templ` and `paint` are 8-bit, of one size and channel count
// (`cell` may be a view into a larger image); `paint` may be `templ` when
// the floor has no lines. SSE2 where the build has it, else plain C++.
CellSums cell_sums(const cv::Mat& cell, const cv::Mat& templ, const cv::Mat& paint, std::uint8_t cut);

// The same, a byte at a time: the reference the tests and the benchmark
// hold the fast one to.
CellSums cell_sums_reference(const cv::Mat& cell, const cv::Mat& templ, const cv::Mat& paint, std::uint8_t cut);

}  // namespace percept::freespace
