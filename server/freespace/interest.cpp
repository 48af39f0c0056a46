#include "freespace/interest.hpp"

#include <cmath>

namespace percept::freespace {

std::vector<double> interest_responses(const std::vector<float>& n, int rows, int cols) {
  const auto at = [&](int r, int c) {
    r = r < 0 ? 0 : r >= rows ? rows - 1 : r;  // the border repeats
    c = c < 0 ? 0 : c >= cols ? cols - 1 : c;
    const float v = n[static_cast<std::size_t>(r * cols + c)];
    return std::isfinite(v) ? static_cast<double>(v) : 1.0;
  };
  std::vector<double> out(static_cast<std::size_t>(rows * cols));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      double s = 8 * at(r, c);
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          if (dr || dc) s -= at(r + dr, c + dc);
        }
      }
      out[static_cast<std::size_t>(r * cols + c)] = s;
    }
  }
  return out;
}

std::optional<InterestPeak> interest_peak(const std::vector<float>& n, int rows, int cols, double min_response) {
  const std::vector<double> resp = interest_responses(n, rows, cols);
  InterestPeak best;
  for (std::size_t i = 0; i < resp.size(); ++i) {
    if (!std::isfinite(n[i])) continue;
    if (best.cell < 0 || resp[i] > best.response) best = {static_cast<int>(i), resp[i]};
  }
  if (best.cell < 0 || best.response < min_response) return std::nullopt;
  return best;
}

}  // namespace percept::freespace
