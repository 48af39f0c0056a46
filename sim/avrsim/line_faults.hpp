#pragma once
// Faults on one direction of the serial line: random bit flips and dropped
// bytes at a rate per byte, and bursts of garbage inserted on request.

#include <cstdint>
#include <random>
#include <vector>

namespace percept::sim {

class LineFaults {
 public:
  explicit LineFaults(std::uint64_t seed) : rng_(seed) {}

  void set_flip_rate(double per_byte) { flip_ = per_byte; }
  void set_drop_rate(double per_byte) { drop_ = per_byte; }
  // Queues `n` random bytes to go out before the next real byte.
  void add_garbage(int n);

  // Passes one byte through the faults, appending what goes on the wire.
  void pass(std::uint8_t byte, std::vector<std::uint8_t>& out);
  // Garbage queued but not yet sent (sent even with no real traffic).
  void drain_garbage(std::vector<std::uint8_t>& out);

  std::uint64_t flipped() const { return flipped_; }
  std::uint64_t dropped() const { return dropped_; }
  std::uint64_t garbage_sent() const { return garbage_sent_; }

 private:
  std::mt19937_64 rng_;
  double flip_ = 0, drop_ = 0;
  int garbage_pending_ = 0;
  std::uint64_t flipped_ = 0, dropped_ = 0, garbage_sent_ = 0;
};

}  // namespace percept::sim
