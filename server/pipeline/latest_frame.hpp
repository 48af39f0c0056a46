#pragma once
// LatestFrame: the hand-over from the camera thread to the pipeline. It
// holds only the newest image: one that arrives while the pipeline is busy
// replaces the one waiting, and that one is counted as dropped.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>

#include "frame_source/frame_source.hpp"

namespace percept::pipeline {

class LatestFrame {
 public:
  void put(capture::CameraFrame frame);
  // The waiting frame, or nullopt after `timeout` or once closed.
  std::optional<capture::CameraFrame> take(std::chrono::milliseconds timeout);
  // Wakes every take() for good.
  void close();
  std::uint64_t dropped() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<capture::CameraFrame> slot_;
  std::uint64_t dropped_ = 0;
  bool closed_ = false;
};

}  // namespace percept::pipeline
