#pragma once
// The one clock of the host side: monotonic, microseconds (DESIGN: "Time").

#include <chrono>
#include <cstdint>

namespace percept {

using Micros = std::int64_t;

inline Micros monotonic_now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace percept
