#pragma once
// The free-space ground truth of a rendered frame, per cell of a grid: how
// much of the cell shows clear carpet (not hidden by an object, a wall or the
// room beyond), and whether it is under an object's footprint on the floor
// (the floor under a robot, the ball, an obstacle or a goal, hidden or not):
// the cell holds the footprint's centre or 2 % of it is under the footprint.
// A ball's footprint is the floor within half its radius of where it rests.

#include <cstdint>
#include <vector>

#include "cell_grid/cell_grid.hpp"
#include "render/renderer.hpp"

namespace percept::sim {

struct FloorCellTruth {
  int rows = 0, cols = 0;
  std::vector<float> clear;              // fraction of the cell's pixels that show clear carpet, row-major
  std::vector<std::uint8_t> footprint;   // 1 where an object's footprint falls in the cell

  // The cell is free floor: nothing stands on it and at least `min_clear` of it shows carpet.
  bool free(int cell, double min_clear) const {
    return !footprint[static_cast<std::size_t>(cell)] && clear[static_cast<std::size_t>(cell)] >= min_clear;
  }
};

FloorCellTruth floor_cell_truth(const Renderer& renderer, const World& world, const RenderedFrame& frame,
                                const grid::CellGrid& grid);

}  // namespace percept::sim
