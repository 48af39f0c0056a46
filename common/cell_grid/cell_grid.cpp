#include "cell_grid/cell_grid.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace percept::grid {

CellGrid::CellGrid(int rows, int cols, cv::Size image) : rows_(rows), cols_(cols), image_(image) {
  if (rows < 1 || cols < 1) throw std::invalid_argument("free-space grid needs at least one row and one column");
  cell_ = {image.width / cols, image.height / rows};
  if (cell_.width < 2 || cell_.height < 2) {
    throw std::invalid_argument("free-space grid of " + std::to_string(rows) + "x" + std::to_string(cols) +
                                " cells does not fit a " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " image");
  }
  origin_ = {(image.width - cols * cell_.width) / 2, image.height - rows * cell_.height};
}

cv::Rect CellGrid::cell(int row, int col) const {
  return {origin_.x + col * cell_.width, origin_.y + row * cell_.height, cell_.width, cell_.height};
}

std::optional<int> CellGrid::cell_of(cv::Point2d p) const {
  const double cx = std::floor((p.x - origin_.x) / cell_.width), cy = std::floor((p.y - origin_.y) / cell_.height);
  if (!(cx >= 0 && cy >= 0 && cx < cols_ && cy < rows_)) return std::nullopt;
  return static_cast<int>(cy) * cols_ + static_cast<int>(cx);
}

}  // namespace percept::grid
