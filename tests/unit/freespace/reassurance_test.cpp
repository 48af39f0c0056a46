// Recognition/reassurance (3.8) on constructed images, and its template folder.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "freespace/reassurance.hpp"

namespace percept::freespace {
namespace {

cv::Mat carpet(cv::Size size, std::uint64_t seed) {
  cv::Mat m(size, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::NORMAL, cv::Scalar(60, 140, 60), cv::Scalar(6, 6, 6));
  return m;
}

cv::Mat ball_on_carpet(int radius, std::uint64_t seed) {
  cv::Mat m = carpet({4 * radius, 4 * radius}, seed);
  cv::circle(m, {2 * radius, 2 * radius}, radius, cv::Scalar(20, 110, 230), cv::FILLED, cv::LINE_AA);
  return m;
}

TEST(Reassurance, NamesTheBallAtAnotherSizeAndNothingOnBareCarpet) {
  Reassurance r;
  r.add("ball", ball_on_carpet(8, 1));
  cv::Rect post(0, 0, 10, 40);
  cv::Mat goal = carpet({30, 40}, 2);
  cv::rectangle(goal, post, cv::Scalar(200, 40, 30), cv::FILLED);
  r.add("goal", goal);
  cv::Mat scene = carpet({320, 240}, 3);
  ball_on_carpet(12, 4).copyTo(scene(cv::Rect(100, 80, 48, 48)));  // 1.5 times the template
  const auto found = r.check(scene, {80, 60, 100, 100}, 0.6);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->label, "ball");
  EXPECT_GT(found->score, 0.8);
  EXPECT_FALSE(r.check(scene, {200, 130, 100, 100}, 0.6));  // carpet only
  EXPECT_FALSE(r.check(scene, {-50, -50, 20, 20}, 0.6));    // off the image
}

TEST(Reassurance, LoadsLabelledTemplatesAndNamesWhatIsWrong) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "percept_reassurance_test";
  fs::remove_all(dir);
  EXPECT_EQ(Reassurance::load(dir.string()).error().code, "missing");
  fs::create_directories(dir);
  EXPECT_EQ(Reassurance::load(dir.string()).error().code, "empty");
  cv::imwrite((dir / "ball_1.png").string(), ball_on_carpet(8, 1));
  cv::imwrite((dir / "ball_2.png").string(), ball_on_carpet(6, 2));
  const auto r = Reassurance::load(dir.string());
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value().size(), 2u);
  std::ofstream(dir / "goal_1.png") << "not a png";
  EXPECT_EQ(Reassurance::load(dir.string()).error().code, "bad_image");
  fs::remove_all(dir);
  EXPECT_THROW(Reassurance().add("tiny", cv::Mat(2, 2, CV_8UC3)), std::invalid_argument);
}

}  // namespace
}  // namespace percept::freespace
