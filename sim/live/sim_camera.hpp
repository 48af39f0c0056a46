#pragma once
// SimCamera: the simulated camera as a FrameSource, driven in time by a
// scenario. Frames come at `fps` on the host clock, in slots a period apart
// from the first, numbered by slot: as from a real camera, a frame whose
// slot passes unread is lost (a gap in the numbers), and a slow reader
// never gets a burst of late ones. Before each, the world steps to that
// time and the head takes the pose `head()` returns (the firmware's servo
// pulses when the firmware runs, else the scenario's head keyframes).
// After each frame `on_ir` gets the true IR distances, for the firmware
// harness to turn into sensor voltages.

#include <array>
#include <functional>
#include <mutex>
#include <optional>
#include <utility>

#include "frame_source/frame_source.hpp"
#include "render/renderer.hpp"
#include "world/scenario.hpp"

namespace percept::sim {

class SimCamera final : public capture::FrameSource {
 public:
  using HeadSource = std::function<std::optional<std::pair<double, double>>()>;  // pan, tilt degrees
  using IrSink = std::function<void(const std::array<double, 5>&)>;

  SimCamera(Scenario scenario, Renderer renderer, RenderOptions options, double fps, std::uint64_t seed);

  void set_head_source(HeadSource h) { head_ = std::move(h); }
  void on_ir(IrSink sink) { ir_ = std::move(sink); }

  std::optional<capture::CameraFrame> next(std::chrono::milliseconds timeout) override;
  std::string describe() const override { return "sim"; }

  // The scenario's head pose now (what the head should be commanded to).
  std::pair<double, double> scripted_head() const;
  double scenario_time_s() const;

 private:
  Scenario scenario_;
  Renderer renderer_;
  RenderOptions options_;
  double period_us_;
  std::uint64_t seed_;
  Micros start_us_ = 0;
  std::uint64_t slot_ = 0;  // the next frame's slot
  HeadSource head_;
  IrSink ir_;
  mutable std::mutex mutex_;  // guards scenario_.world's time for scripted_head()
};

}  // namespace percept::sim
