#include "eval_tool/calibration_eval.hpp"

#include <algorithm>
#include <cmath>

namespace percept::eval {

std::vector<MethodSpec> all_methods() {
  using calibration::Method;
  return {{"svr", Method::kSvr, false}, {"svr+bias", Method::kSvr, true}, {"geometric", Method::kGeometric, false},
          {"hybrid", Method::kHybrid, false}};
}

namespace {

void summarise(AngleTables& t) {
  double table3 = 0;
  for (auto& [tilt, by_angle] : t.cells) {
    double dev = 0;
    for (auto& [angle, cell] : by_angle) {
      double sum = 0;
      for (const auto& [d, got] : cell.by_distance) sum += got;
      cell.mean_deg = sum / static_cast<double>(cell.by_distance.size());
      cell.deviation_deg = std::abs(cell.mean_deg - angle);
      dev += cell.deviation_deg;
    }
    t.tilt_mean_deviation_deg[tilt] = dev / static_cast<double>(by_angle.size());
    table3 += t.tilt_mean_deviation_deg[tilt];
  }
  if (!t.cells.empty()) t.mean_table3_deg = table3 / static_cast<double>(t.cells.size());
  if (t.placed) t.mean_abs_error_deg /= static_cast<double>(t.placed);
}

}  // namespace

AngleTables angle_tables(const std::vector<calibration::Placement>& placements, const calibration::Calibrator& c,
                         const MethodSpec& m, const std::string& object_class) {
  AngleTables t;
  for (const auto& p : placements) {
    const auto got = c.locate(m.method, p.seen, object_class, m.bias);
    if (!got) {
      ++t.unplaced;
      continue;
    }
    ++t.placed;
    t.cells[p.seen.tilt_deg][p.truth.bearing_deg].by_distance[p.truth.range_cm] = got->bearing_deg;
    const double e = std::abs(got->bearing_deg - p.truth.bearing_deg);
    t.mean_abs_error_deg += e;
    t.worst_abs_error_deg = std::max(t.worst_abs_error_deg, e);
  }
  summarise(t);
  return t;
}

DistanceScore distance_score(const std::vector<calibration::Placement>& placements, const calibration::Calibrator& c,
                             const MethodSpec& m, const std::string& object_class) {
  DistanceScore s;
  for (const auto& p : placements) {
    const auto got = c.locate(m.method, p.seen, object_class, m.bias);
    if (!got) {
      ++s.unplaced;
      continue;
    }
    ++s.placed;
    const double e = std::abs(got->range_cm - p.truth.range_cm);
    s.mean_abs_error_cm += e;
    s.mean_rel_error += e / p.truth.range_cm;
    s.worst_rel_error = std::max(s.worst_rel_error, e / p.truth.range_cm);
  }
  if (s.placed) {
    s.mean_abs_error_cm /= static_cast<double>(s.placed);
    s.mean_rel_error /= static_cast<double>(s.placed);
  }
  return s;
}

}  // namespace percept::eval
