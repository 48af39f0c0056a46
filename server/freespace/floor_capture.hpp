#pragma once
// Capturing a bank of the floor model from images of clear floor taken at
// one head tilt (seed 001, 3.1-3.2): each row's template is the per-pixel
// median of the image centre's patch over the images (so a line or a speck
// in one image does not become the template); E is the median SAD each cell
// gives against its row's template, smoothed by a polynomial over the image
// (the paper fitted one; the file keeps its discrete form, eq. 2).

#include <vector>

#include <opencv2/core.hpp>

#include "camera/camera_model.hpp"
#include "camera/head_geometry.hpp"
#include "cell_grid/cell_grid.hpp"
#include "error/result.hpp"
#include "freespace/floor_model.hpp"

namespace percept::freespace {

struct CaptureInput {
  std::vector<cv::Mat> images;      // CV_8UC3 of the grid's image size, clear floor
  double tilt_deg = 0;
  std::vector<bool> row_has_floor;  // per grid row: its centre patch shows floor within range
  int polynomial_degree = 2;        // of E over the image; 0: each cell's own median
  int row_step = 2;                 // E of every row_step-th row; the stage matches the same rows
};

// An error when there is no image, an image of another size or type, or no
// row with floor.
Result<FloorBank> capture_bank(const CaptureInput& input, const grid::CellGrid& grid);

// Where a row's template is cut: the cell-sized patch centred on the image.
cv::Rect template_patch(const grid::CellGrid& grid, int row);

// Per grid row: whether both top corners of its template patch see the
// floor nearer than `max_range_cm` (from the robot's centre) at this head pose.
std::vector<bool> rows_with_floor(const camera::CameraModel& camera, const camera::HeadGeometry& head,
                                  const grid::CellGrid& grid, double pan_deg, double tilt_deg, double max_range_cm);

// Smooths values on the grid (CV_32F, rows x cols) by a least-squares
// polynomial in the cells' image position, over the cells where `use` is
// nonzero; the others are returned as 0.
cv::Mat fit_polynomial(const cv::Mat& values, const cv::Mat& use, int degree);

}  // namespace percept::freespace
