#pragma once
// Exponential backoff between reconnection attempts: min, 2 min, 4 min, ...
// up to max; reset() after a success starts again at min.

#include <chrono>

namespace percept::client {

class Backoff {
 public:
  Backoff(double min_s, double max_s);

  // The wait before the next attempt; each call doubles the following one.
  std::chrono::microseconds next();
  void reset();

 private:
  double min_s_, max_s_, next_s_;
};

}  // namespace percept::client
