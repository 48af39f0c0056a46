// The fuzzy velocity's sets (seed 000, eq. 5) at their breakpoints and
// between them, and the least-cost assignment where greedy would go wrong.
#include "tracking/fuzzy_velocity.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "tracking/assignment.hpp"

namespace percept::tracking {
namespace {

void expect_memberships(double dif, double low, double medium, double high) {
  const Memberships m = memberships(FuzzySets{}, dif);
  EXPECT_NEAR(m.low, low, 1e-9) << "difP " << dif;
  EXPECT_NEAR(m.medium, medium, 1e-9) << "difP " << dif;
  EXPECT_NEAR(m.high, high, 1e-9) << "difP " << dif;
}

TEST(FuzzyVelocity, DefaultSetsAtKnownPoints) {
  // Defaults: low 1 up to 0.005, medium peaks at 0.02, high 1 from 0.06.
  expect_memberships(0.0, 1, 0, 0);
  expect_memberships(0.005, 1, 0, 0);
  expect_memberships(0.0125, 0.5, 0.5, 0);  // half way up medium's rising edge
  expect_memberships(0.02, 0, 1, 0);
  expect_memberships(0.03, 0, 0.75, 0.25);
  expect_memberships(0.04, 0, 0.5, 0.5);
  expect_memberships(0.06, 0, 0, 1);
  expect_memberships(1.0, 0, 0, 1);
  expect_memberships(-0.1, 1, 0, 0);  // a distance is never negative: read as 0
  expect_memberships(std::numeric_limits<double>::quiet_NaN(), 1, 0, 0);
}

TEST(FuzzyVelocity, SetsOfSettingsSumToOneEverywhere) {
  const FuzzySets s{0.01, 0.1, 0.3};
  expect_memberships(0.0, 1, 0, 0);
  const Memberships mid = memberships(s, 0.2);
  EXPECT_NEAR(mid.medium, 0.5, 1e-9);
  EXPECT_NEAR(mid.high, 0.5, 1e-9);
  for (double d = 0; d <= 1.0; d += 0.001) {
    const Memberships m = memberships(s, d);
    EXPECT_NEAR(m.low + m.medium + m.high, 1.0, 1e-9) << d;
    EXPECT_GE(std::min({m.low, m.medium, m.high}), 0.0) << d;
  }
}

TEST(FuzzyVelocity, SetsOutOfOrderAreRefused) {
  EXPECT_NO_THROW(check(FuzzySets{}));
  EXPECT_THROW(check(FuzzySets{0.02, 0.02, 0.06}), std::invalid_argument);
  EXPECT_THROW(check(FuzzySets{0.005, 0.07, 0.06}), std::invalid_argument);
  EXPECT_THROW(check(FuzzySets{-0.1, 0.02, 0.06}), std::invalid_argument);
  EXPECT_THROW(check(FuzzySets{0.005, 0.02, 1.5}), std::invalid_argument);
}

TEST(Assignment, LeastTotalCostWhereGreedyWouldTakeTheCheapestPairFirst) {
  Eigen::MatrixXd cost(2, 2);
  cost << 1, 2,
          2, 8;  // greedy: (0,0) then (1,1) = 9; best: (0,1) + (1,0) = 4
  EXPECT_EQ(assign(cost, 9.21), (std::vector<int>{1, 0}));
}

TEST(Assignment, PairsAtOrOverTheGateAreNeverMade) {
  Eigen::MatrixXd one(1, 2);
  one << 20, 3;
  EXPECT_EQ(assign(one, 9.21), (std::vector<int>{1}));
  Eigen::MatrixXd none(2, 1);
  none << 9.21, std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(assign(none, 9.21), (std::vector<int>{-1, -1}));
  // More pairs under the gate beat a cheaper single one.
  Eigen::MatrixXd more(2, 2);
  more << 0.1, 5,
          0.2, 50;
  EXPECT_EQ(assign(more, 9.21), (std::vector<int>{1, 0}));
  EXPECT_TRUE(assign(Eigen::MatrixXd(0, 3), 9.21).empty());
  EXPECT_EQ(assign(Eigen::MatrixXd(2, 0), 9.21), (std::vector<int>{-1, -1}));
}

TEST(Assignment, RectangularProblemsAssignEachDetectionOnce) {
  Eigen::MatrixXd cost(3, 4);
  cost << 4, 1, 7, 9,
          1, 2, 9, 9,
          9, 9, 9, 0.5;
  EXPECT_EQ(assign(cost, 9.21), (std::vector<int>{1, 0, 3}));
}

}  // namespace
}  // namespace percept::tracking
