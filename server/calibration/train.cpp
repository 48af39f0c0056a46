#include "calibration/train.hpp"

#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

namespace percept::calibration {

namespace {

Svr fit(const Samples& s, const SvrGrid& grid, std::uint64_t seed, const std::string& name, CrossValidation& cv,
        const TrainProgress& progress) {
  cv = cross_validate(s, grid, seed, [&](std::size_t done, std::size_t total) {
    if (progress) progress(name, done, total);
  });
  return Svr::train(s, cv.best.params);
}

std::string cell_text(const std::string& name, const CrossValidation& cv, const char* unit) {
  return fmt::format("  {}: {{c: {}, gamma: {}, epsilon_sd: {}, cv_mean_abs_error_{}: {:.4f}}}\n", name, cv.best.params.c,
                     cv.best.params.gamma, cv.best.params.epsilon, unit, cv.best.mean_abs_error);
}

}  // namespace

CalibrationModel train_model(const std::vector<Placement>& placements, const GeometricModel& geometric,
                             const std::string& object_class, const SvrGrid& grid, std::uint64_t seed,
                             TrainReport* report, const TrainProgress& progress) {
  if (placements.size() < 10) throw std::invalid_argument("calibration: needs at least 10 placements");
  TrainReport r;
  r.placements = placements.size();
  Samples angle, dist, h_angle, h_dist;
  for (const auto& p : placements) {
    angle.x.push_back(CalibrationModel::svr_angle_features(p.seen));
    angle.y.push_back(p.truth.bearing_deg - p.seen.pan_deg);
    dist.x.push_back(CalibrationModel::svr_dist_features(p.seen));
    dist.y.push_back(p.truth.range_cm);
    const auto g = geometric.locate(p.seen);
    if (!g) {
      ++r.off_floor;
      continue;
    }
    h_angle.x.push_back(CalibrationModel::hybrid_features(p.seen));
    h_angle.y.push_back(p.truth.bearing_deg - g->bearing_deg);
    h_dist.x.push_back(h_angle.x.back());
    h_dist.y.push_back(p.truth.range_cm - g->range_cm);
  }
  if (h_angle.size() < 10) throw std::invalid_argument("calibration: fewer than 10 placements reach the floor in the head model");
  CalibrationModel m;
  m.object_class = object_class;
  m.svr_angle = fit(angle, grid, seed, "svr_angle", r.svr_angle, progress);
  m.svr_dist = fit(dist, grid, seed, "svr_dist", r.svr_dist, progress);
  m.hybrid_angle = fit(h_angle, grid, seed, "hybrid_angle", r.hybrid_angle, progress);
  m.hybrid_dist = fit(h_dist, grid, seed, "hybrid_dist", r.hybrid_dist, progress);
  double err = 0;
  for (std::size_t i = 0; i < angle.size(); ++i) err += angle.y[i] - r.svr_angle.out_of_fold[i];
  m.angle_bias_deg = err / static_cast<double>(angle.size());
  if (report) *report = std::move(r);
  return m;
}

std::string manifest_text(const CalibrationModel& m, const TrainReport& r, const std::string& data, std::uint64_t seed,
                          double training_s, int folds) {
  std::string out = "# percept-train calibration\n";
  out += fmt::format("object_class: {}\ndata: \"{}\"\nplacements: {}\noff_floor: {}\nfolds_seed: {}\ntraining_seconds: {:.1f}\n",
                     m.object_class, data, r.placements, r.off_floor, seed, training_s);
  out += fmt::format("angle_bias_deg: {:.4f}\nfolds: {}\nmodels:\n", m.angle_bias_deg, folds);
  out += cell_text("svr_angle", r.svr_angle, "deg");
  out += cell_text("svr_dist", r.svr_dist, "cm");
  out += cell_text("hybrid_angle", r.hybrid_angle, "deg");
  out += cell_text("hybrid_dist", r.hybrid_dist, "cm");
  return out;
}

}  // namespace percept::calibration
