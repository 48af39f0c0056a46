#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgproc.hpp>

#include "vision/colour/blob_detector.hpp"
#include "vision/colour/colour_classifier.hpp"
#include "vision/detector/team_classifier.hpp"

namespace percept::vision {
namespace {

// A carpet-green image with an orange ball, a wide yellow goal and a small
// blue marker, with pixel noise.
cv::Mat scene(cv::RNG& rng) {
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(60, 120, 50));
  cv::circle(img, {80, 160}, 12, cv::Scalar(20, 90, 235), cv::FILLED);
  cv::rectangle(img, cv::Rect(150, 40, 140, 30), cv::Scalar(30, 210, 230), cv::FILLED);
  cv::circle(img, {220, 170}, 6, cv::Scalar(200, 90, 30), cv::FILLED);
  cv::Mat noise(img.size(), CV_8UC3);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 12);
  return img + noise;
}

std::vector<VocObject> truth() {
  return {{"ball", "", cv::Rect(68, 148, 25, 25), false, false},
          {"goal", "yellow", cv::Rect(150, 40, 140, 30), false, false},
          {"teammate", "blue", cv::Rect(214, 164, 13, 13), false, false}};
}

ColourClassifier trained(SvmKernel k) {
  cv::RNG rng(3);
  cv::Mat samples, labels;
  for (int i = 0; i < 6; ++i) sample_pixels(scene(rng), truth(), 40, 80, rng, samples, labels);
  ColourClassifier c;
  c.train(samples, labels, k);
  return c;
}

TEST(ColourBaseline, EachKernelLearnsThePixelColoursAndTheBlobsLandOnTheObjects) {
  for (const auto k : {SvmKernel::kLinear, SvmKernel::kRbf, SvmKernel::kPoly3}) {
    const ColourClassifier c = trained(k);
    cv::RNG rng(99);
    const cv::Mat img = scene(rng);
    const auto blobs = detect_blobs(c, img, {});
    bool ball = false, goal = false, robot = false;
    for (const auto& b : blobs) {
      if (b.cls == "ball" && std::hypot(b.centroid.x - 80, b.centroid.y - 160) < 2) ball = true;
      if (b.cls == "goal" && b.team == "yellow" && std::abs(b.centroid.x - 220) < 3) goal = true;
      if (b.cls == "robot" && b.team == "blue" && std::hypot(b.centroid.x - 220, b.centroid.y - 170) < 2) robot = true;
    }
    EXPECT_TRUE(ball && goal && robot) << kernel_name(k) << ": " << blobs.size() << " blobs";
    EXPECT_EQ(c.classify(cv::Mat(1, 1, CV_8UC3, cv::Scalar(60, 120, 50))).at<std::uint8_t>(0), 0) << kernel_name(k);
  }
}

TEST(ColourBaseline, TheColourTableRoundTripsAndABadFileIsNamed) {
  namespace fs = std::filesystem;
  const ColourClassifier c = trained(SvmKernel::kRbf);
  const fs::path p = fs::temp_directory_path() / ("percept-colour-" + std::to_string(::getpid()) + ".yml.gz");
  c.save(p.string());
  ColourClassifier back;
  back.load(p.string());
  cv::RNG rng(5);
  const cv::Mat img = scene(rng);
  EXPECT_EQ(cv::countNonZero(c.classify(img) != back.classify(img)), 0);
  std::ofstream(p) << "%YAML:1.0\n---\npercept_colour_table: 3\n";
  try {
    back.load(p.string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos);
  }
  fs::remove(p);
  EXPECT_THROW(parse_kernel("cubic"), std::invalid_argument);
}

const cv::Scalar kYellowMarker(30, 210, 230), kBlueMarker(200, 90, 30);

cv::Mat robot_window(cv::RNG& rng, const cv::Scalar& marker) {
  cv::Mat w(40, 40, CV_8UC3, cv::Scalar(15, 15, 18));
  cv::ellipse(w, {20, 8}, {10, 4}, 0, 0, 360, marker, cv::FILLED);
  cv::Mat noise(w.size(), CV_8UC3);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 20);
  return w + noise;
}

// A robot seen edge-on in front of a yellow goal: a dark body narrower than
// the window, its marker a line two pixels high on top, the goal beside it.
cv::Mat edge_on_robot(cv::RNG& rng, const cv::Scalar& marker) {
  cv::Mat w(60, 60, CV_8UC3, cv::Scalar(60, 150, 60));  // carpet
  const cv::Scalar goal(40, 200, 215);
  cv::rectangle(w, cv::Rect(8, 2, 12, 26), goal, cv::FILLED);
  cv::rectangle(w, cv::Rect(40, 2, 12, 26), goal, cv::FILLED);
  cv::rectangle(w, cv::Rect(18, 8, 24, 48), cv::Scalar(20, 20, 24), cv::FILLED);  // body
  cv::rectangle(w, cv::Rect(21, 8, 18, 2), marker, cv::FILLED);
  cv::Mat noise(w.size(), CV_8UC3);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 16);
  return w + noise;
}

// Trains `t` on `train` windows of each team that `make` draws (and as many
// robots with no marker, "", that `no_marker` draws, if given), then
// returns how many of `test` more of each it classifies right.
int right_of(TeamClassifier& t, cv::Mat (*make)(cv::RNG&, const cv::Scalar&), cv::RNG& rng, int train = 40, int test = 20,
             cv::Mat (*no_marker)(cv::RNG&) = nullptr) {
  std::vector<cv::Mat> windows;
  std::vector<std::string> teams;
  for (int i = 0; i < train; ++i) {
    windows.push_back(make(rng, kYellowMarker));
    teams.push_back("yellow");
    windows.push_back(make(rng, kBlueMarker));
    teams.push_back("blue");
    if (no_marker) {
      windows.push_back(no_marker(rng));
      teams.push_back("");
    }
  }
  t.train(windows, teams);
  int right = 0;
  for (int i = 0; i < test; ++i) {
    right += t.classify(make(rng, kYellowMarker)) == "yellow";
    right += t.classify(make(rng, kBlueMarker)) == "blue";
    if (no_marker) right += t.classify(no_marker(rng)).empty();
  }
  return right;
}

TEST(TeamClassifier, TellsTheMarkerColoursApartAndRoundTrips) {
  cv::RNG rng(7);
  TeamClassifier t;
  EXPECT_EQ(right_of(t, robot_window, rng), 40);
  const auto p = std::filesystem::temp_directory_path() / ("percept-team-" + std::to_string(::getpid()) + ".yml.gz");
  t.save(p.string());
  TeamClassifier back;
  back.load(p.string());
  EXPECT_EQ(back.teams(), (std::vector<std::string>{"blue", "yellow"}));
  EXPECT_EQ(back.classify(robot_window(rng, kBlueMarker)), "blue");
  std::filesystem::remove(p);
  EXPECT_THROW(back.load(p.string()), std::runtime_error);
  EXPECT_THROW(t.train({robot_window(rng, kBlueMarker)}, {"yellow"}), std::invalid_argument);
}

TEST(TeamClassifier, AMarkerSeenEdgeOnBeatsAGoalBesideTheRobot) {
  cv::RNG rng(11);
  TeamClassifier t(TeamFeatures::kMarker);
  EXPECT_GE(right_of(t, edge_on_robot, rng), 38);
  // The feature kind travels with the file.
  const auto p = std::filesystem::temp_directory_path() / ("percept-team-kind-" + std::to_string(::getpid()) + ".yml");
  t.save(p.string());
  TeamClassifier back(TeamFeatures::kObject);
  back.load(p.string());
  EXPECT_EQ(back.kind(), TeamFeatures::kMarker);
  std::filesystem::remove(p);
}

// A robot whose top is out of view: the dark body alone.
cv::Mat body_only(cv::RNG& rng) {
  cv::Mat w(40, 40, CV_8UC3, cv::Scalar(60, 150, 60));
  cv::rectangle(w, cv::Rect(6, 0, 28, 36), cv::Scalar(20, 20, 24), cv::FILLED);
  cv::Mat noise(w.size(), CV_8UC3);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 20);
  return w + noise;
}

TEST(TeamClassifier, SaysUnknownForARobotWithNoMarkerInView) {
  cv::RNG rng(13);
  TeamClassifier t;
  EXPECT_GE(right_of(t, robot_window, rng, 30, 10, body_only), 29);
  EXPECT_TRUE(t.answers_unknown());
  EXPECT_EQ(t.teams(), (std::vector<std::string>{"blue", "yellow"})) << "\"\" is not a team";
  const auto p = std::filesystem::temp_directory_path() / ("percept-team-unknown-" + std::to_string(::getpid()) + ".yml");
  t.save(p.string());
  TeamClassifier back;
  back.load(p.string());
  EXPECT_TRUE(back.answers_unknown());
  EXPECT_EQ(back.classify(body_only(rng)), "");
  std::filesystem::remove(p);
}

}  // namespace
}  // namespace percept::vision
