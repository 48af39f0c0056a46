#pragma once
// FloorModel: what the free-space stage compares each image with, captured
// from images of clear floor (seed 001, sections 3.1-3.2). For each head
// tilt it was captured at (a bank): one template per grid row, cut from the
// image's centre; each cell's clear-floor colour, by which a row's template
// is brightened or darkened for each cell (the lens and the light make
// outer cells darker); E, the SAD a clear-floor cell still gives against
// that (eq. 2); the floor's second colour, the lines' paint, if the captures
// showed one; and how far the normalised values D/E of clear floor spread.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "error/result.hpp"

namespace percept::freespace {

struct FloorBank {
  double tilt_deg = 0;
  std::vector<cv::Mat> templates;  // per grid row, CV_8UC3 of the cell size; empty: no floor there (beyond range)
  cv::Mat expected_sad;            // rows x cols CV_32F, E per cell; 0 where the row has no template
  cv::Mat colour;                  // rows x cols CV_32FC3, a clear cell's mean B, G, R
  cv::Vec3f paint{0, 0, 0};        // the lines' colour over the carpet's, per channel; 0: no lines seen
  cv::Mat cut;                     // rows x cols CV_32F, a byte difference clear floor exceeds 1 time in 1000
  float paint_cut = 0;             // a paint-fit residual (paint_check.hpp) clear floor exceeds 1 time in 1000
  float spread = 0;                // robust standard deviation of D/E on clear floor
  mutable std::vector<cv::Scalar> means_;  // of the templates, filled by template_mean()
  std::int32_t row_step = 2;       // E is of every row_step-th row of a cell, and so is each match

  bool row_has_floor(int row) const { return !templates[static_cast<std::size_t>(row)].empty(); }
  // Each row template's mean B, G, R (computed on first use).
  const cv::Scalar& template_mean(int row) const;
  bool has_paint() const { return paint[0] > 0; }
  // The template a cell is matched with: its row's, scaled per channel to
  // the cell's clear-floor colour times `gain` (the light now over then).
  cv::Mat cell_template(int row, int col, double gain) const;
  // The same into `out` (its buffer reused when it fits).
  void cell_template(int row, int col, double gain, cv::Mat& out) const;
  // The lines' paint colour in a cell, at `gain`; none when no paint was seen.
  std::optional<cv::Vec3b> cell_paint(int row, int col, double gain) const;
  // A clear cell's mean byte value (all channels).
  double intensity(int row, int col) const;
};

struct FloorModel {
  int rows = 0, cols = 0;
  cv::Size image;
  std::vector<FloorBank> banks;

  // The bank captured nearest `tilt_deg`, if within `tolerance_deg`.
  const FloorBank* bank_for(double tilt_deg, double tolerance_deg) const;
  // Adds a bank, replacing one captured within 0.5 degrees of it.
  void put(FloorBank bank);
};

// The file: a text header line, then each bank's tilt, templates and
// matrices as raw bytes (little-endian floats). Every size is checked
// against the header before anything is read, and a file that is cut
// short, has bytes left over or holds another grid is an error naming what.
Result<FloorModel> read_floor_model(const std::string& bytes);
Result<FloorModel> load_floor_model(const std::string& path);
std::string write_floor_model(const FloorModel& model);
// Throws std::runtime_error when the file cannot be written.
void save_floor_model(const FloorModel& model, const std::string& path);

}  // namespace percept::freespace
