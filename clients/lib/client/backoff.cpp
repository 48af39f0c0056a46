#include "client/backoff.hpp"

#include <algorithm>

namespace percept::client {

Backoff::Backoff(double min_s, double max_s)
    : min_s_(std::max(min_s, 0.0)), max_s_(std::max(max_s, min_s_)), next_s_(min_s_) {}

std::chrono::microseconds Backoff::next() {
  const double wait_s = next_s_;
  next_s_ = std::min(std::max(next_s_ * 2, 1e-6), max_s_);
  return std::chrono::microseconds(static_cast<std::int64_t>(wait_s * 1e6));
}

void Backoff::reset() { next_s_ = min_s_; }

}  // namespace percept::client
