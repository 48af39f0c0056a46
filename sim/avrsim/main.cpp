// percept-avrsim: the real firmware in simavr, with a pty for the host, IR
// voltages injected from a scenario and faults on request (see harness.hpp
// for the commands it reads on stdin and the events it prints).

#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "avrsim/harness.hpp"
#include "cli/standard_options.hpp"
#include "locate/locate.hpp"
#include "logging/logging.hpp"

namespace po = boost::program_options;

namespace {

// The firmware ELF: `configured` if set, else the installed one
// (share/percept/firmware/ of the prefix this program is in), else the
// build's; throws naming where it looked.
std::string find_firmware(const std::string& configured) {
  if (!configured.empty()) return configured;
  std::vector<std::filesystem::path> candidates;
  if (const auto data = percept::locate::installed_data_dir()) {
    candidates.push_back(*data / "firmware" / "percept-firmware.elf");
  }
#ifdef PERCEPT_DEFAULT_FIRMWARE
  candidates.emplace_back(PERCEPT_DEFAULT_FIRMWARE);
#endif
  const auto l = percept::locate::first_existing(candidates, false);
  if (!l.found) {
    throw std::runtime_error("no firmware ELF (looked in " + l.tried_list() + "): build it or set firmware");
  }
  return l.found->string();
}

}  // namespace

int main(int argc, char** argv) {
  percept::sim::HarnessOptions opt;
  std::uint32_t seed = 1;
  std::string log_level = "info";
  percept::settings::Registry registry;
  registry.add("firmware", &opt.firmware,
               "firmware ELF to run; empty: the one installed with percept-avrsim (share/percept/firmware/), "
               "else the one built with it");
  registry.add("pty.link", &opt.link_path,
               "symlink to create to the pty, the same across reconnects (empty: print the pty path only)");
  registry.add("scenario", &opt.scenario,
               "IR scenario file, lines of `t_s d1 d2 d3 d4 d5` (empty: nothing in range)");
  registry.add("seed", &seed, "seed of the IR noise and line faults");
  registry.add("ir.noise", &opt.noise, "IR noise, spikes and measurement jitter");
  registry.add("speed", &opt.speed, "simulated seconds per wall-clock second");
  registry.add_choice("log.level", &log_level, percept::log_level_names(),
                      "least severe log level shown (stderr; simavr's errors are warn, its notes debug)");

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
    percept::setup_logging("percept-avrsim", log_level);
    opt.firmware = find_firmware(opt.firmware);
    percept::sim::Harness harness(opt);
    return harness.run();
  } catch (const std::exception& e) {
    std::cerr << "percept-avrsim: " << e.what() << "\n";
    return 1;
  }
}
