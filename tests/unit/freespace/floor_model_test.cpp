// The floor template file: a round trip, and every way it can be wrong.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "freespace/floor_model.hpp"
#include "freespace/free_space_stage.hpp"

namespace percept::freespace {
namespace {

FloorModel small_model() {
  FloorModel m;
  m.rows = 2;
  m.cols = 3;
  m.image = {12, 8};
  FloorBank b;
  b.tilt_deg = 30;
  b.spread = 0.1f;
  b.paint = {2.5f, 1.4f, 2.3f};
  b.paint_cut = 40;
  b.templates = {cv::Mat(), cv::Mat(4, 4, CV_8UC3, cv::Scalar(10, 20, 30))};
  b.expected_sad = (cv::Mat_<float>(2, 3) << 0, 0, 0, 100, 110, 120);
  b.colour = cv::Mat(2, 3, CV_32FC3, cv::Scalar(10, 20, 30));
  b.cut = cv::Mat(2, 3, CV_32F, cv::Scalar(25));
  m.banks.push_back(b);
  return m;
}

TEST(FloorModelFile, RoundTrips) {
  const FloorModel m = small_model();
  const auto back = read_floor_model(write_floor_model(m));
  ASSERT_TRUE(back) << back.error().message;
  const FloorModel& r = back.value();
  EXPECT_EQ(r.rows, 2);
  EXPECT_EQ(r.cols, 3);
  EXPECT_EQ(r.image, cv::Size(12, 8));
  ASSERT_EQ(r.banks.size(), 1u);
  const FloorBank& b = r.banks[0];
  EXPECT_EQ(b.tilt_deg, 30);
  EXPECT_FALSE(b.row_has_floor(0));
  EXPECT_TRUE(b.row_has_floor(1));
  EXPECT_EQ(cv::norm(b.templates[1], m.banks[0].templates[1], cv::NORM_INF), 0);
  EXPECT_EQ(b.expected_sad.at<float>(1, 2), 120);
  EXPECT_EQ(b.paint, m.banks[0].paint);
  EXPECT_EQ(b.cut.at<float>(0, 1), 25);
}

TEST(FloorModelFile, ATruncatedFileSaysSoAndNoPrefixIsAccepted) {
  const std::string bytes = write_floor_model(small_model());
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const auto r = read_floor_model(bytes.substr(0, n));
    ASSERT_FALSE(r) << n;
  }
  EXPECT_EQ(read_floor_model(bytes.substr(0, bytes.size() - 1)).error().code, "truncated");
  EXPECT_EQ(read_floor_model(bytes + "x").error().code, "trailing_bytes");
}

TEST(FloorModelFile, ABadHeaderOrValueIsNamed) {
  EXPECT_EQ(read_floor_model("hello\n").error().code, "bad_header");
  EXPECT_EQ(read_floor_model("percept-floor 2 rows=1 cols=1 width=8 height=8 banks=0\n").error().code, "bad_version");
  EXPECT_EQ(read_floor_model("percept-floor 1 rows=0 cols=1 width=8 height=8 banks=0\n").error().code, "bad_header");
  EXPECT_EQ(read_floor_model("percept-floor 1 rows=1 cols=1 width=8 height=8 banks=0 extra\n").error().code, "bad_header");
  std::string bytes = write_floor_model(small_model());
  const std::size_t tilt = bytes.find('\n') + 1;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  bytes.replace(tilt, sizeof nan, reinterpret_cast<const char*>(&nan), sizeof nan);
  EXPECT_EQ(read_floor_model(bytes).error().code, "bad_value");
}

TEST(FloorModelFile, AMissingFileNamesItselfAndTheWayToMakeOne) {
  const auto r = load_floor_model("/nonexistent/floor.percept");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, "missing");
  EXPECT_NE(r.error().message.find("--capture-floor"), std::string::npos);
}

TEST(FloorModelFile, SavedAndLoaded) {
  const auto path = std::filesystem::temp_directory_path() / "percept_floor_test.percept";
  save_floor_model(small_model(), path.string());
  const auto r = load_floor_model(path.string());
  std::filesystem::remove(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value().banks.size(), 1u);
}

TEST(FloorModelFile, AModelOfAnotherGridIsRefusedByTheStage) {
  FreeSpaceConfig config;  // 7 x 8 on 640 x 480
  camera::Intrinsics k;
  EXPECT_THROW(FreeSpaceStage(config, small_model(), k, camera::HeadGeometry{}, ""), std::invalid_argument);
  EXPECT_NO_THROW(FreeSpaceStage(config, FloorModel{}, k, camera::HeadGeometry{}, ""));  // empty: a capture will fill it
}

TEST(FloorModel, BankForTiltKeepsToTheTolerance) {
  FloorModel m = small_model();
  FloorBank other = m.banks[0];
  other.tilt_deg = 40;
  m.put(other);
  EXPECT_EQ(m.banks.size(), 2u);
  EXPECT_EQ(m.bank_for(33, 3)->tilt_deg, 30);
  EXPECT_EQ(m.bank_for(37, 3)->tilt_deg, 40);
  EXPECT_EQ(m.bank_for(50, 3), nullptr);
  other.spread = 0.5f;
  m.put(other);  // replaces the bank at 40
  EXPECT_EQ(m.banks.size(), 2u);
  EXPECT_FLOAT_EQ(m.bank_for(40, 1)->spread, 0.5f);
}

}  // namespace
}  // namespace percept::freespace
