// Svr on a function with a known answer: it learns it, its cross-validation
// prefers a grid cell that fits over one that cannot, and it survives a
// write and a read.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/svr.hpp"

namespace percept::calibration {
namespace {

double truth(double a, double b) { return 20 * std::sin(a / 50) + 0.3 * b; }

Samples samples(double from, double step) {
  Samples s;
  for (double a = from; a < 300; a += step) {
    for (double b = 0; b < 60; b += 7) {
      s.x.push_back({a, b});
      s.y.push_back(truth(a, b));
    }
  }
  return s;
}

TEST(Svr, LearnsASmoothFunctionOfFeaturesInAnyUnits) {
  const Svr svr = Svr::train(samples(0, 10), {100, 0.3, 0.005});
  double worst = 0;
  for (double a = 5; a < 290; a += 23) {
    for (double b = 3; b < 56; b += 11) worst = std::max(worst, std::abs(svr.predict({a, b}) - truth(a, b)));
  }
  EXPECT_LT(worst, 0.3) << "on points between the training ones; the target spans 35";
}

TEST(Svr, CrossValidationPrefersTheCellThatFits) {
  SvrGrid grid;
  grid.c = {0.01, 100};
  grid.gamma = {0.3};
  grid.folds = 4;
  const Samples s = samples(0, 20);
  std::size_t calls = 0;
  const auto cv = cross_validate(s, grid, 7, [&](std::size_t done, std::size_t total) {
    ++calls;
    EXPECT_EQ(total, 2u);
    EXPECT_EQ(done, calls);
  });
  ASSERT_EQ(cv.cells.size(), 2u);
  EXPECT_EQ(calls, 2u);
  EXPECT_DOUBLE_EQ(cv.best.params.c, 100) << "C = 0.01 cannot follow the sine";
  EXPECT_LT(cv.best.mean_abs_error, 0.5 * cv.cells[0].mean_abs_error);
  ASSERT_EQ(cv.out_of_fold.size(), s.size());
  double err = 0;
  for (std::size_t i = 0; i < s.size(); ++i) err += std::abs(cv.out_of_fold[i] - s.y[i]);
  EXPECT_NEAR(err / static_cast<double>(s.size()), cv.best.mean_abs_error, 1e-9) << "the kept predictions are the best cell's";
}

TEST(Svr, WriteThenReadPredictsTheSame) {
  const Svr svr = Svr::train(samples(0, 25), {10, 1, 0.01});
  cv::FileStorage out(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  svr.write(out, "m");
  const std::string text = out.releaseAndGetString();
  cv::FileStorage in(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  const Svr back = Svr::read(in["m"], "test");
  EXPECT_EQ(back.features(), 2u);
  EXPECT_DOUBLE_EQ(back.params().c, 10);
  for (double a : {3.0, 111.0, 250.0}) EXPECT_NEAR(back.predict({a, 9}), svr.predict({a, 9}), 1e-4);
  EXPECT_THROW(Svr::read(in["other"], "test"), std::runtime_error);
  EXPECT_THROW(back.predict({1}), std::invalid_argument);
}

TEST(Svr, TooFewOrRaggedSamplesAreRefused) {
  Samples s;
  s.x = {{1, 2}};
  s.y = {3};
  EXPECT_THROW(Svr::train(s, {}), std::invalid_argument);
  s.x.push_back({1});
  s.y.push_back(4);
  EXPECT_THROW(Svr::train(s, {}), std::invalid_argument);
}

}  // namespace
}  // namespace percept::calibration
