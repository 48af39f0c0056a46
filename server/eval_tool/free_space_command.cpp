// percept-eval free-space: options and output (free_space_eval.hpp holds the logic).
#include <cstdio>
#include <fstream>
#include <iostream>

#include <opencv2/imgcodecs.hpp>

#include "cli/standard_options.hpp"
#include "eval_tool/free_space_command.hpp"
#include "eval_tool/free_space_draw.hpp"
#include "eval_tool/free_space_eval.hpp"
#include "freespace/free_space_stage.hpp"

namespace po = boost::program_options;

namespace percept::eval {
namespace {

// The stage on one image: the grid on stdout (a row of digits per grid row:
// 0 occupied, 1 free, 2 unknown) and drawn to `out`.
int one_image(const FreeSpaceEvalOptions& o, const std::string& path, double pan, double tilt, const std::string& out) {
  if (o.model_path.empty()) throw std::invalid_argument("--image needs --model");
  auto model = freespace::load_floor_model(o.model_path);
  if (!model) throw std::runtime_error(model.error().message);
  pipeline::FrameContext ctx;
  ctx.camera.image = cv::imread(path, cv::IMREAD_COLOR);
  if (ctx.camera.image.empty()) throw std::runtime_error("cannot read " + path);
  ctx.head = pipeline::HeadPoseDeg{pan, tilt};
  const camera::Intrinsics k = o.intrinsics.resized(ctx.camera.image.cols, ctx.camera.image.rows);
  freespace::FreeSpaceStage stage(o.config, std::move(model).value(), k, o.head, "");
  stage.process(ctx);
  const auto& g = ctx.out.free_space();
  for (std::uint32_t r = 0; r < g.rows(); ++r) {
    for (std::uint32_t c = 0; c < g.cols(); ++c) std::cout << static_cast<int>(g.cells()[r * g.cols() + c]);
    std::cout << "\n";
  }
  std::cout << "suggested motion: " << ctx.out.suggested_motion().speed_cm_s() << " cm/s at "
            << ctx.out.suggested_motion().heading_deg() << " deg\n";
  if (!out.empty()) {
    const grid::CellGrid grid(static_cast<int>(g.rows()), static_cast<int>(g.cols()), ctx.camera.image.size());
    cv::imwrite(out, draw_free_space(ctx.camera.image, grid, g, stage.last_match()));
  }
  return 0;
}

}  // namespace

int free_space_main(int argc, char** argv) {
  settings::Registry registry;
  FreeSpaceEvalOptions o;
  o.config.register_all(registry);
  o.vision.register_all(registry);
  o.intrinsics.register_all(registry, "camera.");
  o.head.register_all(registry, "head.");
  cli::StandardOptions standard;
  std::string json_path;
  bool quiet = false, even_only = false;
  std::string image, out;
  double tilt = 30, pan = 0;
  po::options_description desc("Options");
  cli::add_standard_options(desc, standard);
  desc.add_options()("seed", po::value(&o.seed)->default_value(o.seed), "the test scenes (draw a fresh one for a report)")
      ("capture-seed", po::value(&o.capture_seed)->default_value(o.capture_seed), "the clear-floor views of the model")
      ("images", po::value(&o.images)->default_value(o.images), "scenes per lighting condition")
      ("min-clear", po::value(&o.min_clear)->default_value(o.min_clear),
       "a truth cell is free with at least this share of clear carpet and no object's footprint")
      ("model", po::value(&o.model_path)->value_name("FILE"), "score this floor model instead of capturing one")
      ("even-only", po::bool_switch(&even_only), "skip the uneven-light conditions")
      ("no-detector", "do not run the cascade detector on the scenes for comparison")
      ("image", po::value(&image)->value_name("FILE"),
       "instead: run the stage on this one image (with --model, --tilt, --pan) and draw its grid to --out")
      ("tilt", po::value(&tilt)->default_value(tilt), "--image: the head's tilt, degrees")
      ("pan", po::value(&pan)->default_value(pan), "--image: the head's pan, degrees")
      ("out", po::value(&out)->value_name("FILE"), "--image: where to draw the grid (PNG)")
      ("json", po::value(&json_path)->value_name("FILE"), "also write the figures as JSON (- for stdout, then no table)")
      ("quiet", po::bool_switch(&quiet), "no progress on stderr");
  po::variables_map vm;
  if (auto code = cli::parse(argc, argv, "percept-eval free-space",
                             "Scores the free-space stage on simulated scenes against the simulator's truth per\n"
                             "grid cell, at every lux level 570-970 with even and uneven light; also clear floor\n"
                             "before and after normalisation and the lighting adaptation on a ramp and a step.\n"
                             "Usage: percept-eval free-space [--seed N] [--images N] [--json FILE]",
                             desc, standard, registry, vm)) {
    return *code;
  }
  try {
    if (!image.empty()) return one_image(o, image, pan, tilt, out);
    o.uneven = !even_only;
    o.compare_detector = !vm.count("no-detector");
    if (o.compare_detector) o.vision.models_dir = vision::find_models_dir(o.vision.models_dir);
    const Progress progress = [&](const std::string& what, std::uint32_t n, std::uint32_t all) {
      if (!quiet) std::fprintf(stderr, "free-space: %s %u/%u\n", what.c_str(), n, all);
    };
    const FreeSpaceEvalResult r = run_free_space_eval(o, progress);
    if (json_path == "-") {
      std::cout << free_space_json(r, o);
      return 0;
    }
    std::cout << free_space_table(r, o);
    if (!json_path.empty()) std::ofstream(json_path) << free_space_json(r, o);
  } catch (const std::exception& e) {
    std::cerr << "percept-eval free-space: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace percept::eval
