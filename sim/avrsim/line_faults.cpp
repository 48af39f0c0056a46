#include "avrsim/line_faults.hpp"

namespace percept::sim {

void LineFaults::add_garbage(int n) { garbage_pending_ += n > 0 ? n : 0; }

void LineFaults::drain_garbage(std::vector<std::uint8_t>& out) {
  std::uniform_int_distribution<int> byte(0, 255);
  for (; garbage_pending_ > 0; --garbage_pending_, ++garbage_sent_) {
    out.push_back(static_cast<std::uint8_t>(byte(rng_)));
  }
}

void LineFaults::pass(std::uint8_t b, std::vector<std::uint8_t>& out) {
  drain_garbage(out);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (drop_ > 0 && u(rng_) < drop_) {
    ++dropped_;
    return;
  }
  if (flip_ > 0 && u(rng_) < flip_) {
    b = static_cast<std::uint8_t>(b ^ (1u << std::uniform_int_distribution<int>(0, 7)(rng_)));
    ++flipped_;
  }
  out.push_back(b);
}

}  // namespace percept::sim
