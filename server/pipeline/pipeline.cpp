#include "pipeline/pipeline.hpp"

#include <exception>

#include <spdlog/spdlog.h>

#include "time/monotonic.hpp"

namespace percept::pipeline {

void Pipeline::add(std::unique_ptr<Stage> stage, bool enabled) {
  Entry e;
  e.figures.name = stage->name();
  e.figures.enabled = enabled;
  e.stage = std::move(stage);
  entries_.push_back(std::move(e));
}

void Pipeline::run(FrameContext& context) {
  for (auto& e : entries_) {
    if (!e.figures.enabled) continue;
    const Micros t0 = monotonic_now_us();
    std::string error;
    try {
      e.stage->process(context);
    } catch (const std::exception& ex) {
      error = ex.what();
    }
    const Micros us = monotonic_now_us() - t0;
    auto* t = context.out.add_timings();
    t->set_stage(e.figures.name);
    t->set_duration_us(static_cast<std::uint32_t>(us));
    const double ms = static_cast<double>(us) / 1000.0;
    const std::lock_guard lock(mutex_);
    ++e.figures.frames;
    e.figures.total_ms += ms;
    ++e.window_frames;
    e.window_ms += ms;
    if (ms > e.figures.max_ms) e.figures.max_ms = ms;
    if (!error.empty()) {
      ++e.figures.errors;
      if (error != e.last_error) {
        spdlog::warn("pipeline stage_error stage={} frame={} reason=\"{}\"", e.figures.name,
                     context.camera.number, error);
      }
      e.last_error = error;
    }
  }
}

std::vector<StageFigures> Pipeline::figures(bool new_window) {
  const std::lock_guard lock(mutex_);
  std::vector<StageFigures> out;
  for (auto& e : entries_) {
    e.figures.mean_ms = e.window_frames ? e.window_ms / static_cast<double>(e.window_frames) : 0.0;
    out.push_back(e.figures);
    if (!new_window) continue;
    e.window_frames = 0;
    e.window_ms = 0;
    e.figures.max_ms = 0;
  }
  return out;
}

}  // namespace percept::pipeline
