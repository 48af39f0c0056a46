// The rule base against an independent oracle: the same rules written in
// fuzzylite's language (tests/oracle/fusion_rules.fll) and evaluated by the
// `fuzzylite` program in a separate process, over a grid of inputs: every
// value must agree to 1e-6, and where fuzzylite finds no rule to fire (nan)
// the engine must say its value is a fallback.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "fusion/rule_base.hpp"
#include "support/fuzzylite_oracle.hpp"

namespace percept::fusion {
namespace {

using testsupport::OracleRow;

std::vector<OracleRow> grid() {
  std::vector<OracleRow> rows;
  const double angles[][2] = {{12.0, 30.0}, {-7.5, -30.0}, {0.25, 60.0}, {-44.0, -60.0}, {3.0, 0.0}};
  const double ranges[][2] = {{11.0, 15.0}, {52.5, 48.0}, {90.0, 21.0}};
  for (double d = -2.0; d <= 100.0; d += 0.25) {
    for (const auto& a : angles) {
      for (const auto& r : ranges) {
        for (int flags = 0; flags < 4; ++flags) {
          const bool cam = flags & 1, ir = flags & 2;
          rows.push_back({cam ? a[0] : 0, cam ? r[0] : 0, ir ? a[1] : 0, ir ? r[1] : 0, d, cam ? 1.0 : 0.0,
                          ir ? 1.0 : 0.0});
        }
      }
    }
  }
  return rows;
}

void expect_agrees(const FusedValue& mine, double oracle, const OracleRow& row, const char* what) {
  if (std::isnan(oracle)) {
    EXPECT_FALSE(mine.by_rules) << what << " at d=" << row[4] << " cam_ok=" << row[5] << " ir_ok=" << row[6];
  } else {
    EXPECT_TRUE(mine.by_rules) << what << " at d=" << row[4];
    EXPECT_NEAR(mine.value, oracle, 1e-6) << what << " at d=" << row[4] << " cam_ok=" << row[5] << " ir_ok=" << row[6];
  }
}

TEST(FusionOracle, AgreesWithFuzzyliteOverAGrid) {
  const auto dir = std::filesystem::temp_directory_path() / ("fusion_oracle_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string in = (dir / "in.fld").string(), out = (dir / "out.fld").string();
  const std::vector<OracleRow> rows = grid();
  testsupport::write_fld(in, rows);
  testsupport::run_fuzzylite(testsupport::fusion_fll_path(), in, out);
  const auto oracle = testsupport::read_fld_outputs(out);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(oracle.size(), rows.size());

  const RuleBase rules({});
  std::size_t fired = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const OracleRow& r = rows[k];
    const Fused f = rules.evaluate({{r[0], r[1], r[5] > 0}, {r[2], r[3], r[6] > 0}, r[4]});
    expect_agrees(f.bearing, oracle[k].angle, r, "angle");
    expect_agrees(f.range, oracle[k].distance, r, "distance");
    fired += f.bearing.by_rules;
  }
  EXPECT_GT(fired, rows.size() / 3);  // the grid exercises the rules, not only the fallback
}

}  // namespace
}  // namespace percept::fusion
