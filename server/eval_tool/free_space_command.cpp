// percept-eval free-space: options and output (free_space_eval.hpp holds the logic).
#include <cstdio>
#include <fstream>
#include <iostream>

#include "cli/standard_options.hpp"
#include "eval_tool/free_space_command.hpp"
#include "eval_tool/free_space_eval.hpp"

namespace po = boost::program_options;

namespace percept::eval {

int free_space_main(int argc, char** argv) {
  settings::Registry registry;
  FreeSpaceEvalOptions o;
  o.config.register_all(registry);
  o.intrinsics.register_all(registry, "camera.");
  o.head.register_all(registry, "head.");
  cli::StandardOptions standard;
  std::string json_path;
  bool quiet = false, even_only = false;
  po::options_description desc("Options");
  cli::add_standard_options(desc, standard);
  desc.add_options()("seed", po::value(&o.seed)->default_value(o.seed), "the test scenes (draw a fresh one for a report)")
      ("capture-seed", po::value(&o.capture_seed)->default_value(o.capture_seed), "the clear-floor views of the model")
      ("images", po::value(&o.images)->default_value(o.images), "scenes per lighting condition")
      ("min-clear", po::value(&o.min_clear)->default_value(o.min_clear),
       "a truth cell is free with at least this share of clear carpet and no object's footprint")
      ("model", po::value(&o.model_path)->value_name("FILE"), "score this floor model instead of capturing one")
      ("even-only", po::bool_switch(&even_only), "skip the uneven-light conditions")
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
    o.uneven = !even_only;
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
