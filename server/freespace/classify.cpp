#include "freespace/classify.hpp"

#include <algorithm>
#include <cmath>

namespace percept::freespace {

Classified classify(const std::vector<float>& n, const std::vector<float>& outliers, double spread,
                    const ThresholdSettings& s) {
  Classified out;
  out.cells.assign(n.size(), Cell::kUnknown);
  double sum = 0, sum2 = 0;
  int count = 0;
  for (float v : n) {
    if (!std::isfinite(v)) continue;
    sum += v;
    ++count;
  }
  if (count == 0) return out;
  out.mean = sum / count;
  for (float v : n) {
    if (std::isfinite(v)) sum2 += (v - out.mean) * (v - out.mean);
  }
  out.deviation = count > 1 ? std::sqrt(sum2 / (count - 1)) : 0.0;
  const double lo = 1 + s.floor_k * spread, hi = 1 + s.ceiling_k * spread;
  out.threshold = std::clamp(out.mean + out.deviation, lo, std::max(lo, hi));
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!std::isfinite(n[i])) continue;
    const bool busy = n[i] > out.threshold || (i < outliers.size() && outliers[i] > s.max_outlier_share);
    out.cells[i] = busy ? Cell::kOccupied : Cell::kFree;
  }
  return out;
}

}  // namespace percept::freespace
