// perceptd: the perception service (see README.md).

#include <sys/resource.h>

#include <csignal>
#include <exception>
#include <iostream>

#include <spdlog/spdlog.h>

#include "cli/standard_options.hpp"
#include "logging/logging.hpp"
#include "perceptd/config.hpp"
#include "perceptd/service.hpp"
#include "version/version.hpp"

namespace po = boost::program_options;
using namespace percept;

int main(int argc, char** argv) {
  perceptd::Config config;
  settings::Registry registry;
  config.register_all(registry);

  cli::StandardOptions standard;
  double duration_s = 0;
  po::options_description desc("Options");
  cli::add_standard_options(desc, standard);
  std::string sim;
  desc.add_options()("duration", po::value(&duration_s)->default_value(0.0)->value_name("SECONDS"),
                     "stop this many seconds after start-up (the \"ready\" line); 0 runs until SIGINT or SIGTERM")
      ("sim", po::value(&sim)->implicit_value("demo")->value_name("SCENARIO"),
       "run on the built-in simulated robot: the firmware in simavr and the simulated camera\n"
       "(SCENARIO: a YAML file; default: the built-in demo)")
      ("capture-floor", "turn free space on and capture its floor model from the first images (the floor in\n"
                        "view must be clear), saved to free_space.model");

  po::variables_map vm;
  if (auto code = cli::parse(argc, argv, "perceptd",
                             "Real-time perception service for small soccer robots: reads the\n"
                             "camera and the IR/pan-tilt firmware, finds ball, robots and goals,\n"
                             "and streams one frame of objects per image to its clients.",
                             desc, standard, registry, vm)) {
    return *code;
  }

  if (vm.count("capture-floor")) {
    config.free_space.enabled = true;
    config.free_space.capture_at_start = true;
  }
  if (vm.count("sim")) {
    config.capture_source = "sim";
    config.sim.scenario = sim;
  }
  std::signal(SIGPIPE, SIG_IGN);  // a vanished peer is an error value, not a crash
  // A socket per client: net.max_clients (2048) passes the usual soft limit of 1024 descriptors.
  rlimit fds{};
  if (::getrlimit(RLIMIT_NOFILE, &fds) == 0 && fds.rlim_cur < fds.rlim_max) {
    fds.rlim_cur = fds.rlim_max;
    ::setrlimit(RLIMIT_NOFILE, &fds);
  }
  try {
    setup_logging("perceptd", config.log_level);
    spdlog::info("start version={} config={}", kVersion,
                 standard.config_path.empty() ? "(defaults)" : standard.config_path);
    perceptd::Service service(config);
    const auto stats = service.run(duration_s);
    spdlog::info("exit uptime_s={:.2f} status_lines={} frames={} bad_frames={} detect_errors={} dropped_frames={} "
                 "frames_sent={}",
                 static_cast<double>(stats.uptime_us) / 1e6, stats.status_lines, stats.frames, stats.bad_frames,
                 stats.detect_errors, stats.dropped_frames, stats.frames_sent);
  } catch (const std::exception& e) {
    std::cerr << "perceptd: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
