#pragma once
// The free-space grid drawn over its image: each cell's frame green (free),
// red (occupied) or grey (unknown), with its normalised value D/E and its
// share of outlier bytes (seed 001's Fig. 3 and 4 are drawn from these).

#include <string>

#include <opencv2/core.hpp>

#include "cell_grid/cell_grid.hpp"
#include "freespace/floor_matcher.hpp"
#include "percept.pb.h"

namespace percept::eval {

// `g`: the frame's grid; its interest peak is circled. `truth_free` (may be
// empty): a byte per cell, 1 where the truth is free; those frames are thin,
// the others thick.
cv::Mat draw_free_space(const cv::Mat& image, const grid::CellGrid& grid, const v1::FreeSpaceGrid& g,
                        const freespace::MatchResult& match, const std::string& truth_free = {});

}  // namespace percept::eval
