#include "freespace/motion.hpp"

#include <algorithm>
#include <cmath>

namespace percept::freespace {

Motion motion_from_cells(const std::vector<Cell>& cells, int rows, int cols, double max_speed,
                         const std::function<double(int)>& heading_of) {
  Motion best;
  const double centre = cols / 2.0;
  for (int c = 0; c < cols; ++c) {
    int y = 0;
    for (int r = rows - 1; r >= 0 && cells[static_cast<std::size_t>(r * cols + c)] == Cell::kFree; --r) ++y;
    const double off = std::fabs(c + 0.5 - centre);
    if (y > best.free_rows || (y == best.free_rows && y > 0 && off < std::fabs(best.column + 0.5 - centre))) {
      best.free_rows = y;
      best.column = c;
    }
  }
  if (best.free_rows == 0) return Motion{};
  const double top = max_speed * best.free_rows / rows;                // eq. 4
  const double x = best.column + 0.5 - centre, max_x = centre;
  best.speed_cm_s = top - std::fabs(top * x / max_x);                 // eq. 5
  best.heading_deg = heading_of(best.column);
  return best;
}

VotingFilter::Vote VotingFilter::vote_of(const Motion& m) const {
  const bool moving = m.speed_cm_s > 0;
  return {moving ? std::lround(m.heading_deg / settings_.sector_deg) : 0, moving};
}

Motion VotingFilter::push(const Motion& m) {
  const Vote v = vote_of(m);
  window_.emplace_back(v, m);
  while (window_.size() > std::max<std::size_t>(1, settings_.frames)) window_.pop_front();
  const auto votes = [&](const Vote& x) {
    int n = 0;
    for (const auto& w : window_) n += w.first == x;
    return n;
  };
  if (!out_) {
    out_ = window_.back();
    return out_->second;
  }
  const int mine = votes(v), held = votes(out_->first);
  if (v == out_->first || mine > held) out_ = window_.back();
  return out_->second;
}

}  // namespace percept::freespace
