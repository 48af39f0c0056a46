// percept-eval calibration --map DIR [--json FILE]
// DIR is what percept-sim calibration-map wrote (evaluation.csv and
// distance.csv with their images), or placements measured on a real field
// in the same format. Every method (svr, svr with the bias correction,
// geometric, hybrid) is scored twice: end to end, on what the detector finds
// in each image (the paper's way), and on the map's true boxes.
#include "eval_tool/calibration_command.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "calibration/detected/detected_placements.hpp"
#include "cli/standard_options.hpp"
#include "eval_tool/calibration_eval.hpp"
#include "vision/stage/vision_stage.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace percept::eval {

namespace {

// Seed 000's Table 3: the mean deviation per head tilt, and its mean.
const std::map<double, double> kPaperTable3{{20, 1.4}, {35, 1.46}, {50, 2.56}, {65, 2.1}};
constexpr double kPaperMean = 1.88;

struct Scored {
  MethodSpec method;
  AngleTables angle;
  DistanceScore distance;
};

void print_table3(const std::string& title, const std::vector<Scored>& rows) {
  std::printf("\n%s\n%-26s %7s", title.c_str(), "Table 3: mean |deviation|", "paper");
  for (const auto& r : rows) std::printf(" %10s", r.method.label.c_str());
  std::printf("\n");
  for (const auto& [tilt, paper] : kPaperTable3) {
    std::printf("  tilt %2.0f deg %15s %6.2f°", tilt, "", paper);
    for (const auto& r : rows) {
      const auto t = r.angle.tilt_mean_deviation_deg.find(tilt);
      if (t == r.angle.tilt_mean_deviation_deg.end()) std::printf(" %10s", "-");
      else std::printf(" %9.3f°", t->second);
    }
    std::printf("\n");
  }
  const auto line = [&](const char* name, const char* paper, auto value, const char* unit) {
    std::printf("  %-24s %7s", name, paper);
    for (const auto& r : rows) std::printf(" %9.3f%s", value(r), unit);
    std::printf("\n");
  };
  line("mean of Table 3", "1.88°", [](const Scored& r) { return r.angle.mean_table3_deg; }, "°");
  line("single placements: mean", "", [](const Scored& r) { return r.angle.mean_abs_error_deg; }, "°");
  line("single placements: worst", "", [](const Scored& r) { return r.angle.worst_abs_error_deg; }, "°");
  line("distance: mean error", "", [](const Scored& r) { return 100 * r.distance.mean_rel_error; }, "%");
  line("distance: worst error", "", [](const Scored& r) { return 100 * r.distance.worst_rel_error; }, "%");
  line("distance: mean error cm", "", [](const Scored& r) { return r.distance.mean_abs_error_cm; }, " ");
}

// Tables 1 and 2 of one method: the mean angle at each tilt and true angle,
// over the distances placed, and its deviation.
void print_table1(const Scored& r) {
  std::printf("\nTables 1-2, %s: angle got at each distance (cm), their mean, |mean - true|\n", r.method.label.c_str());
  for (const auto& [tilt, by_angle] : r.angle.cells) {
    for (const auto& [angle, cell] : by_angle) {
      std::printf("  tilt %2.0f %6.1f°:", tilt, angle);
      for (const auto& [d, got] : cell.by_distance) std::printf(" %3.0f:%6.2f", d, got);
      std::printf("  mean %6.2f  dev %5.2f\n", cell.mean_deg, cell.deviation_deg);
    }
  }
}

std::string json_of(const std::vector<Scored>& rows) {
  std::string out = "{";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    std::string table3;
    for (const auto& [tilt, dev] : r.angle.tilt_mean_deviation_deg) {
      table3 += fmt::format("{}\"{:.0f}\": {:.4f}", table3.empty() ? "" : ", ", tilt, dev);
    }
    out += fmt::format(
        "{}\"{}\": {{\"table3_deg\": {{{}}}, \"mean_table3_deg\": {:.4f}, \"mean_abs_error_deg\": {:.4f}, "
        "\"worst_abs_error_deg\": {:.4f}, \"angle_placed\": {}, \"distance_mean_rel_error\": {:.5f}, "
        "\"distance_worst_rel_error\": {:.5f}, \"distance_mean_abs_error_cm\": {:.4f}, \"distance_placed\": {}}}",
        i ? ", " : "", r.method.label, table3, r.angle.mean_table3_deg, r.angle.mean_abs_error_deg,
        r.angle.worst_abs_error_deg, r.angle.placed, r.distance.mean_rel_error, r.distance.worst_rel_error,
        r.distance.mean_abs_error_cm, r.distance.placed);
  }
  return out + "}";
}

std::vector<Scored> score(const std::vector<calibration::Placement>& angles,
                          const std::vector<calibration::Placement>& distances, const calibration::Calibrator& c,
                          const std::string& cls) {
  std::vector<Scored> rows;
  for (const auto& m : all_methods()) {
    rows.push_back({m, angle_tables(angles, c, m, cls), distance_score(distances, c, m, cls)});
  }
  return rows;
}

}  // namespace

int calibration_main(int argc, const char* const* argv) {
  calibration::SeeingSettings seeing;
  std::string model = "calibration";
  settings::Registry registry;
  seeing.register_all(registry);
  registry.add("calibration.model", &model, "calibration model folder inside vision.models_dir");
  cli::StandardOptions standard;
  std::string map, json, cls = "ball";
  po::options_description desc("Options");
  cli::add_standard_options(desc, standard);
  desc.add_options()("map", po::value(&map)->value_name("DIR"), "evaluation.csv and distance.csv with their images")
      ("class", po::value(&cls)->default_value(cls), "the placed object's class")
      ("tables", "also print Tables 1-2 of every method")
      ("json", po::value(&json)->value_name("FILE"), "also write the figures as JSON");
  po::variables_map vm;
  if (auto code = cli::parse(argc, argv, "percept-eval calibration",
                             "Scores every calibration method as seed 000's Tables 1-3, end to end.\n"
                             "Usage: percept-eval calibration --map DIR [--json FILE]",
                             desc, standard, registry, vm)) {
    return *code;
  }
  try {
    if (map.empty()) throw std::invalid_argument("--map is required");
    const auto angles = calibration::read_placements((fs::path(map) / "evaluation.csv").string());
    const auto distances = calibration::read_placements((fs::path(map) / "distance.csv").string());
    const calibration::Calibrator c(calibration::GeometricModel(seeing.intrinsics, seeing.head),
                                    calibration::CalibrationModel::load(
                                        (fs::path(vision::find_models_dir(seeing.models_dir)) / model).string()));
    const vision::Detector detector = seeing.detector(cls);  // read once for both maps
    const auto options = seeing.detect.options();
    const auto seen_angles =
        calibration::detect_placements(angles, map, detector, options, seeing.head, cls, "detect evaluation");
    const auto seen_distances =
        calibration::detect_placements(distances, map, detector, options, seeing.head, cls, "detect distance");
    std::printf("end to end: the detector found %zu of %zu (evaluation) and %zu of %zu (distance) placements\n",
                seen_angles.found.size(), angles.size(), seen_distances.found.size(), distances.size());
    const auto detected = score(seen_angles.found, seen_distances.found, c, cls);
    const auto truth = score(angles, distances, c, cls);
    print_table3("End to end (the detector's boxes and centroids):", detected);
    print_table3("On the map's true boxes and centroids:", truth);
    if (vm.count("tables")) {
      for (const auto& r : detected) print_table1(r);
    }
    if (!json.empty()) {
      std::ofstream(json) << "{\"detected\": " << json_of(detected) << ", \"true\": " << json_of(truth)
                          << fmt::format(", \"detected_evaluation\": {}, \"detected_distance\": {}, \"paper_mean_deg\": {}}}\n",
                                         seen_angles.found.size(), seen_distances.found.size(), kPaperMean);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "percept-eval calibration: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace percept::eval
