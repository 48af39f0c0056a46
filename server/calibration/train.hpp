#pragma once
// Training of a CalibrationModel from placements: each of its four SVRs
// gets the (C, gamma) its k-fold cross-validation finds best on the grid,
// then is trained on all of them; the svr angle's out-of-fold mean error is
// the bias correction (seed 000, section 5.1: the mean error added back).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "calibration/geometric.hpp"
#include "calibration/model.hpp"
#include "calibration/placement.hpp"

namespace percept::calibration {

struct TrainReport {
  CrossValidation svr_angle, svr_dist, hybrid_angle, hybrid_dist;
  std::size_t placements = 0;
  std::size_t off_floor = 0;  // placements the geometric model cannot place: not in the hybrid's data
};

using TrainProgress = std::function<void(const std::string& model, std::size_t done, std::size_t total)>;

// Throws std::invalid_argument with fewer than 10 placements.
CalibrationModel train_model(const std::vector<Placement>& placements, const GeometricModel& geometric,
                             const std::string& object_class, const SvrGrid& grid, std::uint64_t seed,
                             TrainReport* report = nullptr, const TrainProgress& progress = {});

// The manifest.yaml of a trained model: class, data, chosen parameters and
// each model's cross-validated error.
std::string manifest_text(const CalibrationModel& model, const TrainReport& report, const std::string& data,
                          std::uint64_t seed, double training_s, int folds);

}  // namespace percept::calibration
