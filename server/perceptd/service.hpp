#pragma once
// Service: perceptd's wiring. Sources (camera, firmware link) feed the
// camera thread, which only captures; the pipeline thread takes the newest
// image, runs the stages and hands the frame to the network server, which
// runs with the status line and signals on the main thread's event loop.

#include <cstdint>

#include "perceptd/config.hpp"
#include "time/monotonic.hpp"

namespace percept::perceptd {

struct RunStats {
  std::uint64_t status_lines = 0;
  Micros uptime_us = 0;
  // Camera frames taken, refused (conform_frame), dropped while the
  // pipeline was busy, and failed by the detector.
  std::uint64_t frames = 0, bad_frames = 0, dropped_frames = 0, detect_errors = 0;
  std::uint64_t frames_sent = 0;  // frames the network side fanned out
};

class Service {
 public:
  explicit Service(const Config& config) : config_(config) {}
  // Runs until a signal arrives, when `duration_s` > 0 that long after
  // start-up (models read, link, camera and listeners open: the "ready"
  // line), or, with capture.stop_at_end, when the camera (a video file) ends.
  RunStats run(double duration_s);

 private:
  const Config& config_;
};

}  // namespace percept::perceptd
