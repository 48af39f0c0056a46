// percept-train camera --images DIR --board 9x6 --square-mm 25
// Fits the camera's intrinsics to chessboard images (every .png, .jpg and
// .jpeg in DIR) and prints the camera.* settings for perceptd's --config,
// with the reprojection error.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <opencv2/imgcodecs.hpp>

#include "calibration/intrinsics_fit.hpp"
#include "cli/standard_options.hpp"
#include "train_tool/calibration_command.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace percept::train {

namespace {

cv::Size parse_board(const std::string& text) {
  int cols = 0, rows = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &cols, &x, &rows, &rest) != 3 || (x != 'x' && x != 'X') || cols < 2 || rows < 2) {
    throw std::invalid_argument("--board '" + text + "': inner corners as COLSxROWS, e.g. 9x6");
  }
  return {cols, rows};
}

std::vector<fs::path> image_files(const std::string& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

int camera_main(int argc, const char* const* argv) {
  settings::Registry registry;
  cli::StandardOptions standard;
  std::string images, board = "9x6", out;
  double square_mm = 25;
  po::options_description desc("Options");
  cli::add_standard_options(desc, standard);
  desc.add_options()("images", po::value(&images)->value_name("DIR"), "chessboard photos from the robot's camera")
      ("board", po::value(&board)->default_value(board), "the board's inner corners, COLSxROWS")
      ("square-mm", po::value(&square_mm)->default_value(square_mm), "a square's side, mm")
      ("out,o", po::value(&out)->value_name("FILE"), "also write the settings to FILE");
  po::variables_map vm;
  if (auto code = cli::parse(argc, argv, "percept-train camera",
                             "Fits the camera.* settings to chessboard images.\n"
                             "Usage: percept-train camera --images DIR [--board 9x6] [--square-mm 25]",
                             desc, standard, registry, vm)) {
    return *code;
  }
  try {
    if (images.empty()) throw std::invalid_argument("--images is required");
    const auto files = image_files(images);
    std::vector<cv::Mat> loaded;
    for (const auto& f : files) loaded.push_back(cv::imread(f.string()));
    const auto fit = calibration::fit_intrinsics(loaded, parse_board(board), square_mm);
    for (std::size_t i = 0; i < fit.used.size(); ++i) {
      std::fprintf(stderr, "%s: reprojection error %.3f px\n", files[fit.used[i]].filename().c_str(), fit.view_rms_px[i]);
    }
    std::fprintf(stderr, "board found in %zu of %zu images; reprojection error %.3f px (RMS)\n", fit.used.size(),
                 files.size(), fit.rms_px);
    const std::string yaml = calibration::intrinsics_yaml(fit.intrinsics);
    std::printf("%s", yaml.c_str());
    if (!out.empty()) std::ofstream(out) << yaml;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "percept-train camera: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace percept::train
