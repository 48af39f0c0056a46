#include "live/sim_camera.hpp"

#include <thread>

namespace percept::sim {

SimCamera::SimCamera(Scenario scenario, Renderer renderer, RenderOptions options, double fps, std::uint64_t seed)
    : scenario_(std::move(scenario)), renderer_(std::move(renderer)), options_(options), period_us_(1e6 / fps),
      seed_(seed) {
  options_.lux = scenario_.lux.value_or(options_.lux);
}

std::pair<double, double> SimCamera::scripted_head() const {
  std::lock_guard lock(mutex_);
  return scenario_.head_at(scenario_.world.time_s);
}

double SimCamera::scenario_time_s() const {
  std::lock_guard lock(mutex_);
  return scenario_.world.time_s;
}

std::optional<capture::CameraFrame> SimCamera::next(std::chrono::milliseconds timeout) {
  const Micros now = monotonic_now_us();
  if (start_us_ == 0) start_us_ = now;
  // A slot gone by unread is gone: the frame of the slot under way now.
  const auto current = static_cast<std::uint64_t>(static_cast<double>(now - start_us_) / period_us_);
  if (current > slot_) slot_ = current;
  const Micros due = start_us_ + static_cast<Micros>(static_cast<double>(slot_) * period_us_);
  if (due > now) {
    if (due - now > timeout.count() * 1000) {
      std::this_thread::sleep_for(timeout);
      return std::nullopt;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(due - now));
  }
  capture::CameraFrame f;
  f.t_capture_us = monotonic_now_us();
  f.number = ++slot_;  // frame k is slot k - 1's
  {
    std::lock_guard lock(mutex_);
    const double t = static_cast<double>(f.t_capture_us - start_us_) / 1e6;
    if (t > scenario_.world.time_s) scenario_.world.step(t - scenario_.world.time_s);
    const auto head = head_ ? head_() : std::nullopt;
    const auto pose = head ? *head : scenario_.head_at(scenario_.world.time_s);
    scenario_.world.self.pan_deg = pose.first;
    scenario_.world.self.tilt_deg = pose.second;
    const Pose self = scenario_.world.self_pose();
    f.field_pose = capture::FieldPose{self.x_cm, self.y_cm, self.heading_deg};
  }
  const RenderedFrame r = renderer_.render(scenario_.world, options_, seed_ * 7 + f.number);
  f.image = r.image;
  f.t_received_us = monotonic_now_us();  // rendering stands in for the camera's exposure and readout
  if (ir_) ir_(r.ir_cm);
  return f;
}

}  // namespace percept::sim
