#include "fusion/fusion_config.hpp"

#include <cmath>
#include <stdexcept>

namespace percept::fusion {

void FusionConfig::validate() const {
  sets.validate();
  if (!(beam_lateral_cm >= 0)) throw std::invalid_argument("fusion.beam_lateral_cm must be >= 0");
  if (!(agree_cm >= 0) || !(agree_fraction >= 0)) {
    throw std::invalid_argument("fusion.agree_cm and fusion.agree_fraction must be >= 0");
  }
}

void FusionConfig::register_all(settings::Registry& r, const std::string& p) {
  r.add(p + "enabled", &enabled, "run the camera/IR fusion stage (fuse) after detection");
  sets.register_all(r, p + "sets.");
  r.add(p + "beam_lateral_cm", &beam_lateral_cm,
        "an object is in an IR beam when its floor point is within this of the beam's axis, cm");
  r.add(p + "agree_cm", &agree_cm,
        "the beam's range is the object's when it agrees with the camera's within max(agree_cm, "
        "agree_fraction x camera range)");
  r.add(p + "agree_fraction", &agree_fraction, "see agree_cm");
  r.add(p + "ir_obstacles", &ir_obstacles,
        "report a valid IR range that no camera object explains as an OBSTACLE (IR sources)");
}

}  // namespace percept::fusion
