#pragma once
// FloorMatcher: one frame's cells against a bank of the floor model: the
// SAD D of each cell (eq. 1) against its row's template brought to the
// cell's clear-floor colour, normalised by E (eq. 2), with the lighting
// adaptation of section 3.7 (eq. 12-14): the mean intensity of the cells
// found free in the last frame (eq. 12, a SAD against a zero template) is
// compared with what the templates expect there; a change within
// `sensitivity` of it moves the templates with it (eq. 14, as a gain, which
// is how a camera's brightness changes), a larger one (a sudden step, a
// shadow) is not followed. The first frame after a reset takes the gain
// from the median over the cells whose colour is the carpet's at another
// brightness, so a model captured in other light starts right; so does a
// frame after `relock_frames` in a row that were not followed or had no
// free cell, so a change of light that lasts is taken up in the end. Each byte is matched with the carpet's template or the
// lines' paint, whichever is nearer, so lines (floor) do not make a cell
// occupied; and the bytes that differ more than clear floor ever does are
// counted, so a small object is not lost in the carpet's texture.

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "cell_grid/cell_grid.hpp"
#include "freespace/classify.hpp"
#include "freespace/floor_model.hpp"

namespace percept::freespace {

struct LightingSettings {
  bool enabled = true;
  double sensitivity = 0.06;  // largest difference of intensity from the templates that is followed, as a share
  std::uint32_t relock_frames = 30;  // after this many frames in a row not followed or with no free cell, start afresh
};

struct MatchResult {
  std::vector<float> sad;         // the paper's D per cell; NaN where the row has no template
  std::vector<float> floor_sad;   // D against the floor's box (carpet to paint), which n normalises
  std::vector<float> normalised;  // n = floor SAD / (E * gain); NaN where not evaluated
  std::vector<float> outliers;    // share of the cell's bytes beyond the clear-floor cut; NaN where not evaluated
  std::vector<float> carpet_outliers;  // the same against the carpet alone
  double gain = 1;                // the light now over that at capture
  bool held = false;              // the light changed more than the sensitivity, or no cell was free: not followed
  bool relocked = false;          // the gain was taken afresh after relock_frames
  std::uint64_t template_builds = 0;  // so far: the cells' templates made (a new bank or gain)
};

class FloorMatcher {
 public:
  explicit FloorMatcher(LightingSettings settings) : settings_(settings) {}

  // `image`: CV_8UC3 of the grid's size. `last` (may be empty): the cells of
  // the previous frame, whose free ones are the lighting region. A byte is
  // an outlier beyond `cut_margin` times the bank's clear-floor cut.
  MatchResult match(const cv::Mat& image, const FloorBank& bank, const grid::CellGrid& grid,
                    const std::vector<Cell>& last, double cut_margin);
  void reset() { bank_ = nullptr; }
  // Share of the cell's pixels the carpet-and-paint fit leaves beyond the
  // bank's paint cut (paint_check.hpp); 0 when the bank has no paint.
  double paint_outliers(const cv::Mat& image, const FloorBank& bank, const grid::CellGrid& grid, int cell) const;

 private:
  void build_templates(const FloorBank& bank, const grid::CellGrid& grid);
  double first_gain(const cv::Mat& image, const FloorBank& bank, const grid::CellGrid& grid) const;
  void sums(const cv::Mat& image, const FloorBank& bank, const grid::CellGrid& grid, MatchResult& m,
            std::vector<float>& level) const;
  void follow_light(const std::vector<float>& level, const FloorBank& bank, const grid::CellGrid& grid,
                    const std::vector<Cell>& last, MatchResult& m);

  LightingSettings settings_;
  const FloorBank* bank_ = nullptr;
  double gain_ = 1, applied_ = 0;
  std::uint32_t stuck_ = 0;  // frames in a row not followed or with no free cell
  std::uint64_t builds_ = 0;
  double cut_margin_ = 1;
  std::vector<cv::Mat> templates_;  // per cell, at gain applied_
  std::vector<std::optional<cv::Vec3b>> paints_;
  std::vector<std::uint8_t> cuts_;
};

}  // namespace percept::freespace
