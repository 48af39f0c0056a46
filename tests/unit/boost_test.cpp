#include <gtest/gtest.h>

#include <random>

#include "vision/haar/boost.hpp"

namespace percept::vision {
namespace {

double stage_rate(const Stage& st, const cv::Mat& values, const std::vector<int>& labels, int label) {
  int n = 0, pass = 0;
  for (int i = 0; i < values.rows; ++i) {
    if (labels[static_cast<std::size_t>(i)] != label) continue;
    ++n;
    double sum = 0;
    for (const auto& s : st.stumps) sum += values.at<float>(i, s.feature) < s.threshold ? s.left : s.right;
    pass += sum >= st.threshold;
  }
  return static_cast<double>(pass) / n;
}

TEST(GentleBoost, ASeparableSetNeedsOneStump) {
  std::mt19937 rng(1);
  std::normal_distribution<float> noise(0, 1);
  cv::Mat values(400, 5, CV_32F);
  std::vector<int> labels(400);
  for (int i = 0; i < 400; ++i) {
    labels[static_cast<std::size_t>(i)] = i < 200 ? 1 : -1;
    for (int j = 0; j < 5; ++j) values.at<float>(i, j) = noise(rng);
    values.at<float>(i, 3) = (i < 200 ? 2.0f : -2.0f) + 0.3f * noise(rng);  // column 3 separates
  }
  StageStats st;
  const Stage s = train_stage(values, labels, {0, 1, 2, 3, 4}, {}, &st);
  ASSERT_EQ(s.stumps.size(), 1u);
  EXPECT_EQ(s.stumps[0].feature, 3);
  EXPECT_GT(s.stumps[0].right, 0);
  EXPECT_GE(st.hit_rate, 0.995);
  EXPECT_EQ(st.false_alarm, 0.0);
  EXPECT_DOUBLE_EQ(stage_rate(s, values, labels, 1), st.hit_rate) << "stats match the stage as evaluated";
}

TEST(GentleBoost, ReachesItsTargetRatesWhereNoSingleFeatureDoes) {
  // Positives sit in a box in (x, y); each coordinate alone is weak.
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(-1, 1);
  const int n = 3000;
  cv::Mat values(n, 4, CV_32F);
  std::vector<int> labels(n);
  for (int i = 0; i < n; ++i) {
    const float x = u(rng), y = u(rng);
    values.at<float>(i, 0) = x;
    values.at<float>(i, 1) = y;
    values.at<float>(i, 2) = u(rng);
    values.at<float>(i, 3) = x + y;
    labels[static_cast<std::size_t>(i)] = (std::fabs(x) < 0.4f && std::fabs(y) < 0.4f) ? 1 : -1;
  }
  StageOptions opt;
  opt.min_hit_rate = 0.99;
  opt.max_false_alarm = 0.05;
  StageStats st;
  const Stage s = train_stage(values, labels, {10, 11, 12, 13}, opt, &st);
  EXPECT_GE(st.hit_rate, 0.99);
  EXPECT_LE(st.false_alarm, 0.05);
  EXPECT_GT(s.stumps.size(), 2u);
  for (const auto& stump : s.stumps) EXPECT_GE(stump.feature, 10) << "ids are the caller's";
  // Same data, same stage: reproducible.
  const Stage again = train_stage(values, labels, {10, 11, 12, 13}, opt);
  ASSERT_EQ(again.stumps.size(), s.stumps.size());
  for (std::size_t i = 0; i < s.stumps.size(); ++i) EXPECT_EQ(again.stumps[i].threshold, s.stumps[i].threshold);
}

}  // namespace
}  // namespace percept::vision
