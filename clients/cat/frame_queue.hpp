#pragma once
// Frames from every source thread to percept-cat's printing thread; bounded
// (the oldest go, counted, when printing cannot keep up).

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>

#include "percept.pb.h"
#include "time/monotonic.hpp"

namespace percept::cat {

struct Received {
  v1::Frame frame;
  Micros t_receipt_us = 0;
};

class FrameQueue {
 public:
  explicit FrameQueue(std::size_t capacity = 10000) : capacity_(capacity) {}

  void push(Received r) {
    {
      std::lock_guard lock(mutex_);
      if (queue_.size() >= capacity_) {
        queue_.pop_front();
        ++dropped_;
      }
      queue_.push_back(std::move(r));
    }
    cv_.notify_one();
  }

  std::optional<Received> pop(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    if (!cv_.wait_for(lock, timeout, [&] { return !queue_.empty(); })) return std::nullopt;
    Received r = std::move(queue_.front());
    queue_.pop_front();
    return r;
  }

  std::uint64_t dropped() const {
    std::lock_guard lock(mutex_);
    return dropped_;
  }

 private:
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Received> queue_;
  std::uint64_t dropped_ = 0;
};

}  // namespace percept::cat
