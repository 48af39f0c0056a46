#include "pipeline/latest_frame.hpp"

namespace percept::pipeline {

void LatestFrame::put(capture::CameraFrame frame, bool wait) {
  {
    std::unique_lock lock(mutex_);
    if (wait) taken_.wait(lock, [&] { return !slot_.has_value() || closed_; });
    if (closed_) return;
    if (slot_) ++dropped_;
    slot_ = std::move(frame);
  }
  cv_.notify_one();
}

std::optional<capture::CameraFrame> LatestFrame::take(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  cv_.wait_for(lock, timeout, [&] { return slot_.has_value() || closed_; });
  if (!slot_) return std::nullopt;
  std::optional<capture::CameraFrame> out = std::move(slot_);
  slot_.reset();
  lock.unlock();
  taken_.notify_all();
  return out;
}

void LatestFrame::close() {
  {
    const std::lock_guard lock(mutex_);
    closed_ = true;
  }
  cv_.notify_all();
  taken_.notify_all();
}

bool LatestFrame::closed() const {
  const std::lock_guard lock(mutex_);
  return closed_;
}

std::uint64_t LatestFrame::dropped() const {
  const std::lock_guard lock(mutex_);
  return dropped_;
}

}  // namespace percept::pipeline
