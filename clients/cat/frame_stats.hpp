#pragma once
// What percept-cat reports on exit: frames received, frames missing by
// frame number per robot, latency from t_sent_us, t_received_us and
// t_capture_us to receipt (the host monotonic clock; meaningful when
// perceptd runs on the same host), and each pipeline stage's time.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "percept.pb.h"
#include "time/monotonic.hpp"

namespace percept::cat {

// Latency samples in µs with nearest-rank percentiles; past `max_samples` a
// uniform reservoir of them is kept.
class LatencySamples {
 public:
  explicit LatencySamples(std::size_t max_samples = 1'000'000) : max_(max_samples) {}
  void add(Micros sample_us);
  std::uint64_t count() const { return seen_; }
  // p in (0, 100]; nullopt without samples.
  std::optional<Micros> percentile(double p) const;

 private:
  std::size_t max_;
  std::vector<Micros> samples_;
  std::uint64_t seen_ = 0;
  std::uint64_t rng_ = 0x9e3779b97f4a7c15ull;
};

struct RobotFrames {
  std::uint64_t frames = 0;
  std::uint64_t missing = 0;  // frame numbers skipped over and not seen later
  std::uint64_t gaps = 0;     // runs of skipped numbers
  std::uint64_t late = 0;     // frames older than one already seen (reordered datagrams)
  std::uint64_t restarts = 0; // numbering went back by more than kRestartSpan: perceptd restarted
  std::uint64_t last = 0;     // highest frame number seen
};

class FrameStats {
 public:
  static constexpr std::uint64_t kRestartSpan = 1000;

  void add(const v1::Frame& frame, Micros t_receipt_us);

  std::uint64_t frames() const { return frames_; }
  std::uint64_t missing() const;
  const std::map<std::uint32_t, RobotFrames>& robots() const { return robots_; }
  const LatencySamples& from_sent() const { return from_sent_; }
  const LatencySamples& from_capture() const { return from_capture_; }
  const LatencySamples& from_received() const { return from_received_; }
  // Each pipeline stage's time per frame (Frame.timings), by stage name.
  const std::map<std::string, LatencySamples>& stages() const { return stages_; }

  // Lines for stderr: "frames=... missing=...", one per robot, the latencies.
  std::vector<std::string> summary() const;

 private:
  std::uint64_t frames_ = 0;
  std::map<std::uint32_t, RobotFrames> robots_;
  LatencySamples from_sent_, from_capture_, from_received_;
  std::map<std::string, LatencySamples> stages_;
};

}  // namespace percept::cat
