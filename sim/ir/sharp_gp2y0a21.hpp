#pragma once
// Model of a Sharp GP2Y0A21YK0F infrared distance sensor (about 10-80 cm):
// output voltage ~ a / d + b beyond the fold-over distance, falling again
// below it (so a very close object reads like a far one, as on the real
// part); a new measurement only every ~38 ms (the part's cycle, with its
// jitter); Gaussian noise on every read; and occasional positive spikes
// (the part's LED current pulses couple into its output).

#include <cstdint>
#include <random>

namespace percept::sim {

struct SharpParams {
  double a_v_cm = 21.0;          // volts x cm
  double b_v = 0.2;              // volts
  double fold_cm = 7.0;          // peak of the curve; below it the voltage falls
  double min_cm = 10.0;          // datasheet range
  double max_cm = 80.0;
  double far_v = 0.25;           // output with nothing in range (beyond ~150 cm)
  double period_ms = 38.3;       // measurement cycle
  double period_jitter_ms = 9.6;
  double noise_v = 0.010;        // standard deviation per read
  double spike_probability = 0.01;  // per read
  double spike_v = 0.6;          // mean height of a spike
};

class SharpGp2y0a21 {
 public:
  explicit SharpGp2y0a21(SharpParams params = {}, std::uint64_t seed = 1);

  // Noise-free output for an object at `distance_cm` (any distance >= 0).
  double ideal_volts(double distance_cm) const;
  // Inverse of ideal_volts on the sensor's range (the host's calibration
  // uses the same law); clamped to [min_cm, max_cm] outside it.
  double distance_for_volts(double volts) const;

  // What the ADC sees at time `t_us` with the object at `distance_cm`: the
  // last measurement (renewed every period) plus noise and spikes.
  double read_volts(std::int64_t t_us, double distance_cm);

  void set_noise(bool on) { noise_on_ = on; }
  const SharpParams& params() const { return p_; }

 private:
  SharpParams p_;
  std::mt19937_64 rng_;
  bool noise_on_ = true;
  bool have_measurement_ = false;
  std::int64_t next_update_us_ = 0;
  double measured_v_ = 0.0;
};

}  // namespace percept::sim
