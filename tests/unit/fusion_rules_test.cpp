// The TS rule base (seed 000, R1-R8, eq. 4): the sets' memberships at known
// distances, each rule firing alone, eq. 4 at a crossover, and a rule whose
// consequent needs a missing value dropping out.
#include "fusion/rule_base.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

namespace percept::fusion {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Camera and IR disagree on purpose, so each answer names the rule it came from.
RuleInputs both(double d) { return {{12.0, 11.0, true}, {30.0, 15.0, true}, d}; }

TEST(DistanceSets, MembershipsAtKnownDistances) {
  const DistanceSets s;
  using A = std::array<double, kSets>;
  EXPECT_EQ(s.memberships(0), (A{1, 0, 0, 0}));
  EXPECT_EQ(s.memberships(19), (A{0.5, 0.5, 0, 0}));
  EXPECT_EQ(s.memberships(23), (A{0, 1, 0, 0}));
  EXPECT_EQ(s.memberships(30), (A{0, 0.5, 0.5, 0}));
  EXPECT_EQ(s.memberships(40), (A{0, 0, 1, 0}));
  const A at51 = s.memberships(51);
  EXPECT_NEAR(at51[2], 0.6, 1e-12);
  EXPECT_NEAR(at51[3], 0.4, 1e-12);
  EXPECT_EQ(s.memberships(500), (A{0, 0, 0, 1}));
  EXPECT_EQ(s.memberships(kNan), (A{0, 0, 0, 0}));
  EXPECT_EQ(s.memberships(std::numeric_limits<double>::infinity()), (A{0, 0, 0, 0}));
}

TEST(DistanceSets, RejectsBreakpointsOutOfOrder) {
  DistanceSets s;
  EXPECT_NO_THROW(s.validate());
  s.close_from_cm = 20;  // before shadow_to_cm (21)
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = {};
  s.far_from_cm = s.close_to_cm;  // a crossover that does not rise
  EXPECT_THROW(s.validate(), std::invalid_argument);
}

TEST(RuleBase, ShadowAloneTakesTheCameraForBoth) {  // R1, R2
  const Fused f = RuleBase({}).evaluate(both(10));
  EXPECT_DOUBLE_EQ(f.range.value, 11.0);
  EXPECT_EQ(f.range.origin, Origin::camera);
  EXPECT_DOUBLE_EQ(f.bearing.value, 12.0);
  EXPECT_EQ(f.bearing.origin, Origin::camera);
  EXPECT_TRUE(f.range.by_rules && f.bearing.by_rules);
}

TEST(RuleBase, VeryCloseAloneTakesIrDistanceAndCameraAngle) {  // R3, R4
  const Fused f = RuleBase({}).evaluate(both(23));
  EXPECT_DOUBLE_EQ(f.range.value, 15.0);
  EXPECT_EQ(f.range.origin, Origin::ir);
  EXPECT_DOUBLE_EQ(f.bearing.value, 12.0);
  EXPECT_EQ(f.bearing.origin, Origin::camera);
}

TEST(RuleBase, CloseAloneTakesIrDistanceAndTheMeanAngle) {  // R5, R6
  const Fused f = RuleBase({}).evaluate(both(40));
  EXPECT_DOUBLE_EQ(f.range.value, 15.0);
  EXPECT_EQ(f.range.origin, Origin::ir);
  EXPECT_DOUBLE_EQ(f.bearing.value, 21.0);  // 0.5 * 12 + 0.5 * 30
  EXPECT_EQ(f.bearing.origin, Origin::fused);
}

TEST(RuleBase, FarAloneTakesTheIrForBoth) {  // R7, R8
  const Fused f = RuleBase({}).evaluate(both(75));
  EXPECT_DOUBLE_EQ(f.range.value, 15.0);
  EXPECT_EQ(f.range.origin, Origin::ir);
  EXPECT_DOUBLE_EQ(f.bearing.value, 30.0);
  EXPECT_EQ(f.bearing.origin, Origin::ir);
}

TEST(RuleBase, WeightedAverageAtCrossovers) {  // eq. 4
  const RuleBase rules({});
  // d = 30: VERYCLOSE 0.5 (R4: 12), CLOSE 0.5 (R6: 21) -> 16.5
  EXPECT_DOUBLE_EQ(rules.evaluate(both(30)).bearing.value, 16.5);
  // d = 19: SHADOW 0.5 (R1: 11), VERYCLOSE 0.5 (R3: 15) -> 13, from both sensors
  const Fused f = rules.evaluate(both(19));
  EXPECT_DOUBLE_EQ(f.range.value, 13.0);
  EXPECT_EQ(f.range.origin, Origin::fused);
  // d = 51: CLOSE 0.6 (R6: 21), FAR 0.4 (R8: 30) -> 24.6
  EXPECT_NEAR(rules.evaluate(both(51)).bearing.value, 24.6, 1e-12);
}

TEST(RuleBase, RuleNeedingMissingIrDropsOut) {
  const RuleBase rules({});
  RuleInputs in = both(30);
  in.ir.present = false;
  // R6 drops out; R4 alone (psi 0.5) gives the angle.
  const Fused f = rules.evaluate(in);
  EXPECT_DOUBLE_EQ(f.bearing.value, 12.0);
  EXPECT_TRUE(f.bearing.by_rules);
  // R3 and R5 drop out: no distance rule is left; the camera's is the fallback.
  EXPECT_DOUBLE_EQ(f.range.value, 11.0);
  EXPECT_EQ(f.range.origin, Origin::camera);
  EXPECT_FALSE(f.range.by_rules);
}

TEST(RuleBase, RuleNeedingMissingCameraDropsOut) {
  RuleInputs in = both(40);
  in.camera = {kNan, 11.0, true};  // a non-finite value counts as missing
  const Fused f = RuleBase({}).evaluate(in);
  EXPECT_FALSE(f.bearing.by_rules);  // R6 needs a(camera)
  EXPECT_DOUBLE_EQ(f.bearing.value, 30.0);
  EXPECT_EQ(f.bearing.origin, Origin::ir);
  EXPECT_DOUBLE_EQ(f.range.value, 15.0);
}

TEST(RuleBase, NothingKnownGivesNoValue) {
  const Fused f = RuleBase({}).evaluate({{}, {}, kNan});
  EXPECT_EQ(f.bearing.origin, Origin::none);
  EXPECT_EQ(f.range.origin, Origin::none);
  EXPECT_FALSE(std::isnan(f.bearing.value) || std::isnan(f.range.value));
}

}  // namespace
}  // namespace percept::fusion
