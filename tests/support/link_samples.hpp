#pragma once
// Helpers for tests of the host link: wait for a condition, and collect the
// IrSamples a Link delivers on its thread.

#include <chrono>
#include <cstddef>
#include <mutex>
#include <thread>
#include <vector>

#include "link/link.hpp"

namespace percept::testing {

template <class Pred>
bool wait_until(Pred pred, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return pred();
}

// Pass std::ref(collector) to Link::on_sample.
class SampleCollector {
 public:
  void operator()(const link::IrSample& s) {
    std::lock_guard lock(m_);
    samples_.push_back(s);
  }
  std::size_t size() const {
    std::lock_guard lock(m_);
    return samples_.size();
  }
  std::vector<link::IrSample> since(std::size_t from) const {
    std::lock_guard lock(m_);
    return {samples_.begin() + static_cast<std::ptrdiff_t>(std::min(from, samples_.size())), samples_.end()};
  }
  std::vector<link::IrSample> all() const { return since(0); }

 private:
  mutable std::mutex m_;
  std::vector<link::IrSample> samples_;
};

}  // namespace percept::testing
