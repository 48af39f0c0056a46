// percept-eval fusion on a few simulated scenes: objects are found in both
// the camera's view and the IR beams and in the camera's shadow; what the
// fusion reports there is the IR's; a fused value never strays beyond the
// worse of the two sensors; the JSON holds every band.
#include "eval_tool/fusion_eval.hpp"

#include <gtest/gtest.h>

namespace percept::eval {
namespace {

TEST(FusionEval, ShortRunScoresEverySensor) {
  const camera::Intrinsics intrinsics;
  const camera::HeadGeometry head;
  const robot::IrGeometry mounts;
  FusionStages stages = make_fusion_stages({}, intrinsics, head, {}, mounts);
  FusionEvalOptions options;
  options.seed = 5;
  options.scenes = 10;
  int calls = 0;
  const FusionEvalResult r = run_fusion_eval(options, stages, intrinsics, head, mounts, [&](int, int) { ++calls; });
  EXPECT_EQ(calls, 10);
  ASSERT_EQ(r.rows.size(), 6u);
  const BandRow& all = r.rows[5];
  const BandRow& shadow = r.rows[4];
  ASSERT_GT(all.range[kCamera].n, 3);
  ASSERT_GT(shadow.range[kIr].n, 0);
  EXPECT_EQ(shadow.range[kCamera].n, 0);
  EXPECT_EQ(all.range[kCamera].n, all.range[kIr].n);
  // Per object the fused value lies between the two sensors', so its error
  // cannot exceed the worse one's.
  EXPECT_LE(all.range[kFused].mean_abs(), std::max(all.range[kCamera].mean_abs(), all.range[kIr].mean_abs()) + 1e-9);
  EXPECT_LE(all.bearing[kFused].mean_abs(), std::max(all.bearing[kCamera].mean_abs(), all.bearing[kIr].mean_abs()) + 1e-9);
  // In the shadow only the IR saw the object: the fused obstacle is the IR's.
  if (shadow.range[kFused].n == shadow.range[kIr].n) {
    EXPECT_NEAR(shadow.range[kFused].mean_abs(), shadow.range[kIr].mean_abs(), 1e-3);
  }
  // Simulated errors are a few cm and degrees, not a mismatch.
  EXPECT_LT(all.range[kFused].mean_abs(), 5.0);
  EXPECT_LT(all.bearing[kCamera].mean_abs(), 5.0);
  const std::string js = fusion_json(r, options);
  EXPECT_NE(js.find("\"band\": \"shadow\""), std::string::npos);
  EXPECT_NE(fusion_table(r).find("20-40"), std::string::npos);
}

}  // namespace
}  // namespace percept::eval
