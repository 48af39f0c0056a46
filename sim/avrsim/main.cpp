// percept-avrsim: the real firmware in simavr, with a pty for the host, IR
// voltages injected from a scenario and faults on request (see harness.hpp
// for the commands it reads on stdin and the events it prints).

#include <iostream>

#include "avrsim/harness.hpp"
#include "cli/standard_options.hpp"

namespace po = boost::program_options;

#ifndef PERCEPT_DEFAULT_FIRMWARE
#define PERCEPT_DEFAULT_FIRMWARE ""
#endif

int main(int argc, char** argv) {
  percept::sim::HarnessOptions opt;
  opt.firmware = PERCEPT_DEFAULT_FIRMWARE;
  std::uint32_t seed = 1;
  percept::settings::Registry registry;
  registry.add("firmware", &opt.firmware, "firmware ELF to run");
  registry.add("pty.link", &opt.link_path,
               "symlink to create to the pty, the same across reconnects (empty: print the pty path only)");
  registry.add("scenario", &opt.scenario,
               "IR scenario file, lines of `t_s d1 d2 d3 d4 d5` (empty: nothing in range)");
  registry.add("seed", &seed, "seed of the IR noise and line faults");
  registry.add("ir.noise", &opt.noise, "IR noise, spikes and measurement jitter");
  registry.add("speed", &opt.speed, "simulated seconds per wall-clock second");

  percept::cli::StandardOptions standard;
  po::options_description desc("Options");
  percept::cli::add_standard_options(desc, standard);
  desc.add_options()("duration", po::value(&opt.duration_s)->default_value(0.0)->value_name("SECONDS"),
                     "stop after this much simulated time; 0 runs until `quit` or end of stdin");
  po::variables_map vm;
  if (auto code = percept::cli::parse(
          argc, argv, "percept-avrsim",
          "Runs the percept firmware (ATmega328P) in simavr with its serial port on a pty.\n"
          "Commands on stdin: ir, noise, flip, drop, garbage, disconnect, reset, stats, quit;\n"
          "events on stdout: pty, pulse, host_frame, reset, disconnect, stats, error.",
          desc, standard, registry, vm)) {
    return *code;
  }
  opt.seed = seed;
  if (opt.speed <= 0) {
    std::cerr << "percept-avrsim: speed must be > 0\n";
    return 2;
  }
  try {
    percept::sim::Harness harness(opt);
    return harness.run();
  } catch (const std::exception& e) {
    std::cerr << "percept-avrsim: " << e.what() << "\n";
    return 1;
  }
}
