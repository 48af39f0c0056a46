#pragma once
// CellGrid: the image divided into rows x cols equal cells (the free-space
// grid of seed 001, 8x7 cells of 64x64 at 512x448). Cells are whole pixels;
// the rows left over at the top (the far floor) and the columns left over at
// both sides are outside every cell, so the grid sits on the bottom edge,
// the floor nearest the robot.

#include <optional>

#include <opencv2/core/types.hpp>

namespace percept::grid {

class CellGrid {
 public:
  // Throws std::invalid_argument for an empty grid or cells under 2 px.
  CellGrid(int rows, int cols, cv::Size image);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int count() const { return rows_ * cols_; }
  cv::Size image() const { return image_; }
  cv::Size cell_size() const { return cell_; }
  cv::Rect cell(int row, int col) const;
  // Index row * cols + col of the cell that holds the pixel, if any.
  std::optional<int> cell_of(cv::Point2d pixel) const;

 private:
  int rows_, cols_;
  cv::Size image_, cell_;
  cv::Point origin_;
};

}  // namespace percept::grid
