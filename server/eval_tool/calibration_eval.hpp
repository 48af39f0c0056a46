#pragma once
// The calibration's accuracy as seed 000 reports it (section 5.1, Tables
// 1-3): at each head tilt and true angle, the mean angle over the distances
// placed (Table 1), its absolute deviation from the true angle (Table 2) and
// each tilt's mean deviation (Table 3); beside them the mean and worst error
// of single placements, and the distance error in per cent.

#include <map>
#include <string>
#include <vector>

#include "calibration/calibrator.hpp"
#include "calibration/placement.hpp"

namespace percept::eval {

struct AngleCell {          // one (tilt, true angle) of Table 1
  std::map<double, double> by_distance;  // distance cm -> angle got
  double mean_deg = 0;      // Table 1's last column
  double deviation_deg = 0; // Table 2: |mean - true|
};

struct AngleTables {
  std::map<double, std::map<double, AngleCell>> cells;  // tilt -> true angle -> cell
  std::map<double, double> tilt_mean_deviation_deg;     // Table 3
  double mean_abs_error_deg = 0;   // over single placements
  double worst_abs_error_deg = 0;
  double mean_table3_deg = 0;      // the mean of Table 3 (the paper: 1.88)
  std::size_t placed = 0, unplaced = 0;
};

struct DistanceScore {
  double mean_rel_error = 0;  // |got - true| / true, mean
  double worst_rel_error = 0;
  double mean_abs_error_cm = 0;
  std::size_t placed = 0, unplaced = 0;
};

struct MethodSpec {
  std::string label;  // "svr", "svr+bias", "geometric", "hybrid"
  calibration::Method method;
  bool bias = false;
};
std::vector<MethodSpec> all_methods();

AngleTables angle_tables(const std::vector<calibration::Placement>& placements, const calibration::Calibrator& c,
                         const MethodSpec& m, const std::string& object_class);
DistanceScore distance_score(const std::vector<calibration::Placement>& placements, const calibration::Calibrator& c,
                             const MethodSpec& m, const std::string& object_class);

}  // namespace percept::eval
