// percept-train calibration --placements CSV --out DIR
// Trains the svr and hybrid calibrations (server/calibration/model.hpp) on
// the placements; with --detect (the default) each placement's image goes
// through the detector first, so the models learn the centroids and boxes
// they will get at run time.
#include "train_tool/calibration_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "calibration/detected/detected_placements.hpp"
#include "calibration/train.hpp"
#include "cli/standard_options.hpp"
#include "settings/list.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace percept::train {

namespace {

struct CalibrationTrainSettings {
  calibration::SeeingSettings seeing;  // camera.*, head.*, vision.*
  std::string c_grid = "1,10,100,1000";
  std::string gamma_grid = "0.03,0.1,0.3,1,3";
  double epsilon = 0.01;
  std::uint32_t folds = 5;
  std::uint32_t seed = 1;

  void register_all(settings::Registry& r) {
    seeing.register_all(r);
    r.add("train.svr_c", &c_grid, "the SVRs' C values to cross-validate (comma-separated)");
    r.add("train.svr_gamma", &gamma_grid, "the SVRs' RBF gamma values to cross-validate, on standardised features");
    r.add("train.svr_epsilon", &epsilon, "the SVRs' epsilon tube, in standard deviations of the target");
    r.add("train.svr_folds", &folds, "cross-validation folds");
    r.add("train.seed", &seed, "seed of the folds' shuffle");
  }
};

std::vector<double> numbers(const std::string& list, const char* what) {
  std::vector<double> out;
  for (const auto& item : settings::split_list(list)) {
    std::size_t used = 0;
    const double v = std::stod(item, &used);
    if (used != item.size() || !(v > 0)) throw std::invalid_argument(std::string(what) + ": '" + item + "' is not a positive number");
    out.push_back(v);
  }
  if (out.empty()) throw std::invalid_argument(std::string(what) + " is empty");
  return out;
}

// The placements as the detector sees them (unless `detect` is off), and
// the size of their images.
std::pair<std::vector<calibration::Placement>, cv::Size> seen_placements(const std::string& csv, const std::string& cls,
                                                                         bool detect, const CalibrationTrainSettings& s) {
  auto placements = calibration::read_placements(csv);
  if (!detect) return {placements, {s.seeing.intrinsics.width_px, s.seeing.intrinsics.height_px}};
  const auto d = calibration::detect_placements(placements, fs::path(csv).parent_path().string(), s.seeing, cls, "detect");
  std::fprintf(stderr, "detect: %zu of %zu placements found (%zu missed, %zu without an image)\n", d.found.size(),
               placements.size(), d.missed, d.no_image);
  return {d.found, d.image_size};
}

void print_report(const calibration::TrainReport& r) {
  const auto row = [](const char* name, const calibration::CrossValidation& cv, const char* unit) {
    std::printf("%-13s C=%-6g gamma=%-5g cross-validated mean abs error %.3f %s\n", name, cv.best.params.c,
                cv.best.params.gamma, cv.best.mean_abs_error, unit);
  };
  row("svr angle", r.svr_angle, "deg");
  row("svr distance", r.svr_dist, "cm");
  row("hybrid angle", r.hybrid_angle, "deg");
  row("hybrid dist.", r.hybrid_dist, "cm");
}

}  // namespace

int calibration_main(int argc, const char* const* argv) {
  CalibrationTrainSettings s;
  settings::Registry registry;
  s.register_all(registry);
  cli::StandardOptions standard;
  std::string placements, out, cls = "ball";
  po::options_description desc("Options");
  cli::add_standard_options(desc, standard);
  desc.add_options()("placements", po::value(&placements)->value_name("CSV"),
                     "placements (server/calibration/placement.hpp; percept-sim calibration-map writes calibration.csv)")
      ("out,o", po::value(&out)->value_name("DIR"), "model folder to write (perceptd: vision.models_dir/calibration)")
      ("class", po::value(&cls)->default_value(cls), "the placed object's class")
      ("no-detect", "train on the CSV's boxes as they are (no detector pass over the images)")
      ("trainauto", "also cross-validate OpenCV's trainAuto on raw features, for comparison (slow)");
  po::variables_map vm;
  if (auto code = cli::parse(argc, argv, "percept-train calibration",
                             "Trains the svr and hybrid calibrations from placements.\n"
                             "Usage: percept-train calibration --placements CSV --out DIR",
                             desc, standard, registry, vm)) {
    return *code;
  }
  try {
    if (placements.empty() || out.empty()) throw std::invalid_argument("--placements and --out are required");
    calibration::SvrGrid grid{numbers(s.c_grid, "train.svr_c"), numbers(s.gamma_grid, "train.svr_gamma"), s.epsilon,
                              static_cast<int>(s.folds)};
    const auto t0 = std::chrono::steady_clock::now();
    const auto [seen, size] = seen_placements(placements, cls, !vm.count("no-detect"), s);
    calibration::TrainReport report;
    const calibration::GeometricModel geometric(s.seeing.intrinsics.resized(size.width, size.height), s.seeing.head);
    auto model = calibration::train_model(seen, geometric, cls, grid, s.seed, &report,
                                                [](const std::string& m, std::size_t done, std::size_t total) {
                                                  std::fprintf(stderr, "\r%s: grid cell %zu of %zu   ", m.c_str(), done, total);
                                                  if (done == total) std::fprintf(stderr, "\n");
                                                });
    model.image_width_px = size.width;
    model.image_height_px = size.height;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    model.save(out, calibration::manifest_text(model, report, placements, s.seed, seconds, grid.folds));
    print_report(report);
    std::printf("svr angle bias (mean error, section 5.1): %+.3f deg\n", model.angle_bias_deg);
    if (vm.count("trainauto")) {
      calibration::Samples raw;
      for (const auto& p : seen) {
        raw.x.push_back(calibration::CalibrationModel::svr_angle_features(p.seen));
        raw.y.push_back(p.truth.bearing_deg - p.seen.pan_deg);
      }
      std::printf("trainAuto    svr angle: cross-validated mean abs error %.3f deg\n",
                  calibration::trainauto_mean_abs_error(raw, grid.folds, s.seed));
    }
    std::printf("wrote %s (%.1f s)\n", out.c_str(), seconds);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "percept-train calibration: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace percept::train
