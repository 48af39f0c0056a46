#include "freespace/floor_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "freespace/paint_check.hpp"
#include "freespace/sad.hpp"

namespace percept::freespace {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
// A cell is the carpet at another brightness when its channels' ratios to
// the captured colour agree within this factor (a wall or a robot's do not).
constexpr double kCarpetCast = 1.15;
// The cells' templates are made again when the gain has moved this much
// (a 1.5 % change is 2 grey levels of the carpet, under its texture's noise).
constexpr double kRebuildGain = 0.015;

double median(std::vector<double> v) {
  if (v.empty()) return 1;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

void FloorMatcher::build_templates(const FloorBank& bank, const grid::CellGrid& grid) {
  if (bank_ == &bank && std::fabs(gain_ - applied_) < kRebuildGain * applied_) return;
  const auto n = static_cast<std::size_t>(grid.count());
  templates_.resize(n);
  paints_.resize(n);
  cuts_.resize(n);
  for (int r = 0; r < grid.rows(); ++r) {
    for (int c = 0; c < grid.cols(); ++c) {
      const auto i = static_cast<std::size_t>(r * grid.cols() + c);
      bank.cell_template(r, c, gain_, templates_[i]);
      paints_[i] = bank.cell_paint(r, c, gain_);
      cuts_[i] = static_cast<std::uint8_t>(std::clamp(cut_margin_ * gain_ * bank.cut.at<float>(r, c), 1.0, 255.0));
    }
  }
  applied_ = gain_;
  bank_ = &bank;
  ++builds_;
}

void FloorMatcher::sums(const cv::Mat& image, const FloorBank& bank, const grid::CellGrid& grid, MatchResult& m,
                        std::vector<float>& level) const {
  std::vector<float>& floor_sad = m.floor_sad;
  const auto n = static_cast<std::size_t>(grid.count());
  m.sad.assign(n, kNaN);
  m.outliers.assign(n, kNaN);
  m.carpet_outliers.assign(n, kNaN);
  floor_sad.assign(n, kNaN);
  level.assign(n, kNaN);
  for (int r = 0; r < grid.rows(); ++r) {
    if (!bank.row_has_floor(r)) continue;
    for (int c = 0; c < grid.cols(); ++c) {
      const std::size_t i = static_cast<std::size_t>(r * grid.cols() + c);
      const CellSums s = cell_sums(image(grid.cell(r, c)), templates_[i], paints_[i], cuts_[i], bank.row_step);
      const auto bytes = static_cast<float>(s.bytes);
      m.sad[i] = static_cast<float>(s.sad);
      floor_sad[i] = static_cast<float>(s.floor_sad);
      m.outliers[i] = static_cast<float>(s.outliers) / bytes;
      m.carpet_outliers[i] = static_cast<float>(s.carpet_outliers) / bytes;
      level[i] = static_cast<float>(s.intensity) / bytes;
    }
  }
}

void FloorMatcher::follow_light(const std::vector<float>& level, const FloorBank& bank, const grid::CellGrid& grid,
                                const std::vector<Cell>& last, MatchResult& m) {
  double now = 0, expected = 0;
  for (std::size_t i = 0; i < level.size(); ++i) {
    const bool region = last.size() == level.size() ? last[i] == Cell::kFree : true;
    if (!region || !std::isfinite(level[i])) continue;
    now += level[i];
    expected += applied_ * bank.intensity(static_cast<int>(i) / grid.cols(), static_cast<int>(i) % grid.cols());
  }
  if (expected <= 0) {
    m.held = true;  // no free cell to follow the light in
    return;
  }
  if (std::fabs(now - expected) <= settings_.sensitivity * expected) gain_ = applied_ * now / expected;  // from the next frame
  else m.held = true;
}

double FloorMatcher::paint_outliers(const cv::Mat& image, const FloorBank& bank, const grid::CellGrid& grid,
                                    int cell) const {
  if (!bank.has_paint()) return 0;
  const int r = cell / grid.cols(), c = cell % grid.cols();
  const cv::Vec3f carpet = bank.colour.at<cv::Vec3f>(r, c) * static_cast<float>(applied_);
  return freespace::paint_outliers(image(grid.cell(r, c)), PaintFit(carpet, bank.paint.mul(carpet)),
                                   bank.paint_cut * static_cast<float>(std::max(1.0, cut_margin_ * applied_)));
}

double FloorMatcher::first_gain(const cv::Mat& image, const FloorBank& bank, const grid::CellGrid& grid) const {
  std::vector<double> carpet, all;
  for (int r = 0; r < grid.rows(); ++r) {
    if (!bank.row_has_floor(r)) continue;
    for (int c = 0; c < grid.cols(); ++c) {
      const cv::Scalar now = cv::mean(image(grid.cell(r, c)));
      const cv::Vec3f then = bank.colour.at<cv::Vec3f>(r, c);
      double lo = 1e9, hi = 0, sum = 0;
      for (int k = 0; k < 3; ++k) {
        const double q = now[k] / std::max(1.f, then[k]);
        lo = std::min(lo, q);
        hi = std::max(hi, q);
        sum += q / 3;
      }
      all.push_back(sum);
      if (hi < kCarpetCast * lo) carpet.push_back(sum);
    }
  }
  return std::clamp(median(carpet.empty() ? all : carpet), 0.05, 20.0);
}

MatchResult FloorMatcher::match(const cv::Mat& image, const FloorBank& bank, const grid::CellGrid& grid,
                                const std::vector<Cell>& last, double cut_margin) {
  const bool fresh = bank_ != &bank || cut_margin != cut_margin_;
  if (fresh) gain_ = 1;
  cut_margin_ = cut_margin;
  if (fresh) bank_ = nullptr;
  build_templates(bank, grid);
  MatchResult m;
  std::vector<float> level;
  sums(image, bank, grid, m, level);
  const bool none_free = !last.empty() && std::none_of(last.begin(), last.end(), [](Cell c) { return c == Cell::kFree; });
  if (fresh) stuck_ = 0;
  m.relocked = stuck_ >= std::max<std::uint32_t>(1, settings_.relock_frames);
  if (settings_.enabled && (fresh || m.relocked)) {
    stuck_ = 0;
    gain_ = first_gain(image, bank, grid);
    build_templates(bank, grid);
    sums(image, bank, grid, m, level);
  } else if (settings_.enabled) {
    follow_light(level, bank, grid, last, m);
    stuck_ = m.held || none_free ? stuck_ + 1 : 0;
  }
  m.gain = applied_;
  m.template_builds = builds_;
  m.normalised.assign(m.sad.size(), kNaN);
  for (std::size_t i = 0; i < m.sad.size(); ++i) {
    const float e = bank.expected_sad.at<float>(static_cast<int>(i) / grid.cols(), static_cast<int>(i) % grid.cols());
    if (std::isfinite(m.floor_sad[i]) && e > 0) m.normalised[i] = static_cast<float>(m.floor_sad[i] / (e * applied_));
  }
  return m;
}

}  // namespace percept::freespace
