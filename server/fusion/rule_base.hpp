#pragma once
// The Takagi-Sugeno rule base of seed 000, section 4: rules R1-R8 exactly as
// written, each a linear consequent in the camera's and the IR sensor's
// value, combined by eq. 4, S = sum(psi_i z_i) / sum(psi_i), separately for
// the angle and the distance. psi_i is the membership of the rule-input
// distance in the rule's set. A rule whose consequent needs a value that is
// missing drops out of both sums; when every rule drops out the value comes
// from whichever sensor has it (the camera first). No allocation, no NaN.

#include <array>
#include <cstdint>

#include "fusion/distance_sets.hpp"

namespace percept::fusion {

enum class Origin : std::uint8_t { none, camera, ir, fused };

// One sensor's view of one object, around the mass centre.
struct Reading {
  double bearing_deg = 0, range_cm = 0;
  bool present = false;  // a reading with a non-finite value counts as absent
};

struct RuleInputs {
  Reading camera;     // a(camera), d(camera)
  Reading ir;         // a(S_i), d(S_i)
  double distance_cm; // the antecedent's input (see choose_rule_distance)
};

struct FusedValue {
  double value = 0;
  Origin origin = Origin::none;
  bool by_rules = false;  // false: no rule could fire; value is the fallback
};

struct Fused {
  FusedValue bearing, range;
};

// One rule: IF distance is `set` THEN `output` = camera_weight * camera + ir_weight * ir.
struct Rule {
  Set set;
  bool angle;  // true: the angle output; false: the distance output
  double camera_weight, ir_weight;
};

// R1..R8 in the paper's order.
inline constexpr std::array<Rule, 8> kRules{{
    {Set::shadow, false, 1.0, 0.0},     // R1: IF SHADOW THEN distance = d(camera)
    {Set::shadow, true, 1.0, 0.0},      // R2: IF SHADOW THEN angle = a(camera)
    {Set::veryclose, false, 0.0, 1.0},  // R3: IF VERYCLOSE THEN distance = d(S_i)
    {Set::veryclose, true, 1.0, 0.0},   // R4: IF VERYCLOSE THEN angle = a(camera)
    {Set::close, false, 0.0, 1.0},      // R5: IF CLOSE THEN distance = d(S_i)
    {Set::close, true, 0.5, 0.5},       // R6: IF CLOSE THEN angle = 0.5 a(camera) + 0.5 a(S_i)
    {Set::far, false, 0.0, 1.0},        // R7: IF FAR THEN distance = d(S_i)
    {Set::far, true, 0.0, 1.0},         // R8: IF FAR THEN angle = a(S_i)
}};

class RuleBase {
 public:
  explicit RuleBase(const DistanceSets& sets) : sets_(sets) {}
  Fused evaluate(const RuleInputs& in) const noexcept;
  const DistanceSets& sets() const { return sets_; }

 private:
  DistanceSets sets_;
};

}  // namespace percept::fusion
