#include "live/sim_robot.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <spdlog/spdlog.h>

#include "locate/locate.hpp"

namespace percept::sim {

namespace fs = std::filesystem;

void SimRobotConfig::register_all(settings::Registry& r, const std::string& p) {
  r.add(p + "scenario", &scenario, "scenario YAML for --sim; empty or demo: the built-in one");
  r.add(p + "fps", &fps, "simulated camera frames per second");
  r.add(p + "seed", &seed, "seed of the simulated camera's noise (two robots on one machine: give each its own)");
  r.add(p + "avrsim", &avrsim,
        "percept-avrsim program; empty: the one installed beside perceptd, else the one built with it");
  render.register_all(r, p + "render.");
}

std::string find_avrsim(const std::string& configured) {
  if (!configured.empty()) return configured;
  std::vector<fs::path> candidates;
  if (const auto beside = locate::beside_self("percept-avrsim")) candidates.push_back(*beside);
#ifdef PERCEPT_AVRSIM_BUILT
  candidates.emplace_back(PERCEPT_AVRSIM_BUILT);
#endif
  const auto l = locate::first_existing(candidates, false);
  if (!l.found) {
    throw std::runtime_error("percept-avrsim not found (looked in " + l.tried_list() +
                             "): build it (scripts/run does) or set sim.avrsim");
  }
  return l.found->string();
}

SimRobot::SimRobot(const SimRobotConfig& config, const camera::Intrinsics& intrinsics,
                   const camera::HeadGeometry& head) {
  Scenario scenario = config.scenario.empty() || config.scenario == "demo" ? Scenario::demo()
                                                                             : Scenario::load(config.scenario);
  port_ = (fs::temp_directory_path() / ("percept-sim-firmware-" + std::to_string(::getpid()))).string();
  const std::string avrsim = find_avrsim(config.avrsim);
  // It prints an event per servo change and host frame: keep only the last few.
  firmware_ = std::make_unique<process::ChildProcess>(std::vector<std::string>{avrsim, "--set", "pty.link=" + port_},
                                                      256);
  if (!firmware_->wait_for([](const std::string& l) { return l.rfind("pty ", 0) == 0; }, std::chrono::seconds(5))) {
    throw std::runtime_error(avrsim + " did not start (no pty)");
  }
  spdlog::info("sim firmware=\"{}\" port={}", avrsim, port_);
  Renderer renderer(intrinsics, head, scenario.world.field);
  camera_ = std::make_unique<SimCamera>(std::move(scenario), std::move(renderer), config.render, config.fps, config.seed);
  camera_->on_ir([this](const std::array<double, 5>& cm) {
    char line[96];
    try {
      for (std::size_t i = 0; i < cm.size(); ++i) {
        std::snprintf(line, sizeof line, "ir %zu %.2f", i + 1, cm[i]);
        firmware_->send_line(line);
      }
    } catch (const std::exception& e) {
      if (!harness_gone_) spdlog::error("sim firmware_harness_gone error=\"{}\"", e.what());
      harness_gone_ = true;
    }
  });
}

SimRobot::~SimRobot() {
  if (firmware_) {
    try {
      firmware_->send_line("quit");
    } catch (const std::exception&) {
    }
    firmware_->finish();
  }
}

}  // namespace percept::sim
