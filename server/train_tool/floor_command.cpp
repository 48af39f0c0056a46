// percept-train floor --images DIR --out FILE [--tilt DEG]
// The free-space floor model from images of clear floor: one bank per head
// tilt. The tilt of each image comes from DIR/manifest.jsonl (percept-sim
// clear-floor writes it), else every image is at --tilt.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

#include <opencv2/imgcodecs.hpp>

#include "cell_grid/cell_grid.hpp"
#include "cli/standard_options.hpp"
#include "freespace/floor_capture.hpp"
#include "freespace/free_space_config.hpp"
#include "train_tool/calibration_command.hpp"
#include "vision/dataset/sim_manifest.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace percept::train {
namespace {

fs::path find_image(const fs::path& dir, const std::string& name) {
  for (const fs::path& p : {dir / "images" / name, dir / "JPEGImages" / name, dir / name}) {
    if (fs::exists(p)) return p;
  }
  throw std::runtime_error("the manifest names " + name + ", which is not in " + dir.string());
}

// Image paths by head tilt (tenths of a degree).
std::map<long, std::vector<fs::path>> images_by_tilt(const fs::path& dir, double tilt) {
  std::map<long, std::vector<fs::path>> out;
  const auto facts = vision::read_sim_manifest(dir.string());
  if (!facts.empty()) {
    for (const auto& [name, f] : facts) {
      if (!f.tilt_deg) throw std::runtime_error("the manifest gives no head tilt for " + name);
      out[std::lround(*f.tilt_deg * 10)].push_back(find_image(dir, name));
    }
    return out;
  }
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") out[std::lround(tilt * 10)].push_back(e.path());
  }
  return out;
}

}  // namespace

int floor_main(int argc, const char* const* argv) {
  settings::Registry registry;
  freespace::FreeSpaceConfig config;
  camera::Intrinsics intrinsics;
  camera::HeadGeometry head;
  config.register_all(registry);
  intrinsics.register_all(registry, "camera.");
  head.register_all(registry, "head.");
  cli::StandardOptions standard;
  std::string images, out;
  double tilt = 0;
  po::options_description desc("Options");
  cli::add_standard_options(desc, standard);
  desc.add_options()("images", po::value(&images)->value_name("DIR"), "images of clear floor (and manifest.jsonl)")
      ("tilt", po::value(&tilt)->default_value(tilt), "the head's tilt, degrees, when DIR has no manifest")
      ("out,o", po::value(&out)->value_name("FILE"), "the floor model to write");
  po::variables_map vm;
  if (auto code = cli::parse(argc, argv, "percept-train floor",
                             "Captures the free-space floor model (templates, E, paint) from images of clear\n"
                             "floor, one bank per head tilt (docs/free-space.md).\n"
                             "Usage: percept-train floor --images DIR --out FILE [--tilt DEG]",
                             desc, standard, registry, vm)) {
    return *code;
  }
  try {
    if (images.empty() || out.empty()) throw std::invalid_argument("--images and --out are required");
    const auto groups = images_by_tilt(images, tilt);
    if (groups.empty()) throw std::runtime_error("no image in " + images);
    const camera::CameraModel camera(intrinsics);
    freespace::FloorModel model;
    for (const auto& [tenths, paths] : groups) {
      freespace::CaptureInput in;
      in.tilt_deg = static_cast<double>(tenths) / 10;
      in.polynomial_degree = static_cast<int>(config.polynomial_degree);
      in.row_step = static_cast<int>(config.row_step);
      for (const auto& p : paths) in.images.push_back(cv::imread(p.string(), cv::IMREAD_COLOR));
      const cv::Size size = in.images.front().size();
      if (size.empty()) throw std::runtime_error("cannot read " + paths.front().string());
      const camera::CameraModel scaled(intrinsics.resized(size.width, size.height));
      const grid::CellGrid grid(static_cast<int>(config.rows), static_cast<int>(config.cols), size);
      in.row_has_floor = freespace::rows_with_floor(scaled, head, grid, 0, in.tilt_deg, config.max_range_cm);
      auto bank = freespace::capture_bank(in, grid);
      if (!bank) throw std::runtime_error(bank.error().message + " (tilt " + std::to_string(in.tilt_deg) + ")");
      model.rows = grid.rows();
      model.cols = grid.cols();
      model.image = size;
      model.put(std::move(bank).value());
      std::fprintf(stderr, "floor: tilt %.1f deg from %zu images\n", in.tilt_deg, paths.size());
    }
    freespace::save_floor_model(model, out);
    std::fprintf(stderr, "floor: %zu banks in %s\n", model.banks.size(), out.c_str());
  } catch (const std::exception& e) {
    std::cerr << "percept-train floor: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace percept::train
