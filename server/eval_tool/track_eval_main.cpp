// percept-eval tracks: options and output of the track evaluation
// (track_eval.hpp holds the logic).
#include <cstdio>
#include <fstream>
#include <iostream>

#include "cli/standard_options.hpp"
#include "eval_tool/track_eval.hpp"
#include "eval_tool/track_eval_main.hpp"

namespace po = boost::program_options;

namespace percept::eval {

int tracks_main(int argc, char** argv) {
  settings::Registry registry;
  TrackEvalOptions o;
  o.vision.register_all(registry);
  o.tracking.register_all(registry);
  o.intrinsics.register_all(registry, "camera.");
  o.head.register_all(registry, "head.");
  cli::StandardOptions standard;
  std::string json_path;
  bool quiet = false;
  po::options_description desc("Options");
  cli::add_standard_options(desc, standard);
  desc.add_options()("seed", po::value(&o.seed)->default_value(o.seed), "the scenario's motion and the sensor noise")
      ("frames", po::value(&o.frames)->default_value(o.frames), "frames to render and track (30 a second)")
      ("withhold", po::value(&o.withheld_frames)->default_value(o.withheld_frames),
       "frames whose ball detection is withheld, once, half way (0: none)")
      ("scenario", po::value(&o.scenario)->value_name("FILE"),
       "a scenario YAML (docs/simulator.md) instead of the built-in one; the seed then drives the noise only")
      ("json", po::value(&json_path)->value_name("FILE"), "also write the figures as JSON (- for stdout, then no table)")
      ("quiet", po::bool_switch(&quiet), "no progress on stderr");
  po::variables_map vm;
  if (auto code = cli::parse(argc, argv, "percept-eval tracks",
                             "Tracks objects through a simulated run (moving ball, robots, panning head) with\n"
                             "the detect and track stages, against the simulator's truth: identity switches per\n"
                             "1000 frames, velocity error (cm/s RMS) and whether the ball's track survives\n"
                             "withheld detections.\n"
                             "Usage: percept-eval tracks [--seed N] [--frames N] [--json FILE]",
                             desc, standard, registry, vm)) {
    return *code;
  }
  try {
    o.vision.models_dir = vision::find_models_dir(o.vision.models_dir);
    const auto progress = [&](std::uint32_t n, std::uint32_t all) {
      if (!quiet && (n % 50 == 0 || n == all)) std::fprintf(stderr, "tracked %u/%u frames\n", n, all);
    };
    const TrackEvalResult r = run_track_eval(o, progress);
    if (json_path == "-") {
      std::cout << json(r);
      return 0;
    }
    std::cout << table(r);
    if (!json_path.empty()) std::ofstream(json_path) << json(r);
  } catch (const std::exception& e) {
    std::cerr << "percept-eval tracks: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace percept::eval
