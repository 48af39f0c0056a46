#pragma once
// Distances in front of the five IR sensors over time. A scenario file has
// one keyframe per line, `t_s d1 d2 d3 d4 d5` (seconds, cm), in time order;
// `#` starts a comment. Between keyframes distances are interpolated
// linearly; after the last one they hold. Commands can override a sensor.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace percept::sim {

class IrScenario {
 public:
  static constexpr int kSensors = 5;
  using Distances = std::array<double, kSensors>;

  // Everything at `cm` (default: nothing in range).
  explicit IrScenario(double cm = 150.0);
  // Throws std::runtime_error naming the file and line on bad input.
  static IrScenario load(const std::string& path);

  Distances at(std::int64_t t_us) const;
  // From now on sensor `index` (0-based) reads `cm`, whatever the keyframes say.
  void override_sensor(int index, double cm);

 private:
  struct Key {
    std::int64_t t_us;
    Distances d;
  };
  std::vector<Key> keys_;
  std::array<double, kSensors> override_{};
  std::array<bool, kSensors> overridden_{};
};

}  // namespace percept::sim
