#pragma once
// SimRobot: the whole simulated robot for perceptd --sim: the real firmware
// in percept-avrsim on a pty (the Link connects to it as to a real board),
// and the simulated camera, whose IR distances go to the harness so the
// firmware reads the world's sensors.

#include <cstdint>
#include <memory>
#include <string>

#include "live/sim_camera.hpp"
#include "process/child_process.hpp"
#include "settings/registry.hpp"

namespace percept::sim {

struct SimRobotConfig {
  std::string scenario;  // YAML file; "" or "demo": the built-in scenario
  double fps = 30;
  std::uint32_t seed = 1;  // the camera's noise; robots on one machine want their own
  std::string avrsim;    // percept-avrsim to run; "": the one installed beside perceptd, else the build's
  RenderOptions render;

  void register_all(settings::Registry& registry, const std::string& prefix);
};

class SimRobot {
 public:
  // Throws std::runtime_error (scenario, harness) with what to fix.
  SimRobot(const SimRobotConfig& config, const camera::Intrinsics& intrinsics, const camera::HeadGeometry& head);
  ~SimRobot();

  // The pty the firmware's serial port is on.
  const std::string& port() const { return port_; }
  SimCamera& camera() { return *camera_; }

 private:
  std::string port_;
  std::unique_ptr<process::ChildProcess> firmware_;
  std::unique_ptr<SimCamera> camera_;
  bool harness_gone_ = false;
};

// Where percept-avrsim is: `configured` if set, else next to the running
// program (installed, bin/), else the build's; throws naming where it looked.
std::string find_avrsim(const std::string& configured);

}  // namespace percept::sim
