#pragma once
// LatestFrame: the hand-over from the camera thread to the pipeline. It
// holds only the newest image: one that arrives while the pipeline is busy
// replaces the one waiting, and that one is counted as dropped (a live
// camera); or put() waits until the pipeline has taken it (a file).

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>

#include "frame_source/frame_source.hpp"

namespace percept::pipeline {

class LatestFrame {
 public:
  // `wait`: until the frame waiting before has been taken (or closed).
  void put(capture::CameraFrame frame, bool wait = false);
  // The waiting frame, or nullopt after `timeout` or once closed and empty.
  std::optional<capture::CameraFrame> take(std::chrono::milliseconds timeout);
  // No more frames: a waiting one can still be taken, then take() returns
  // nullopt at once.
  void close();
  bool closed() const;
  std::uint64_t dropped() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_, taken_;
  std::optional<capture::CameraFrame> slot_;
  std::uint64_t dropped_ = 0;
  bool closed_ = false;
};

}  // namespace percept::pipeline
