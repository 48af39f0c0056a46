// percept-cat's statistics (gaps per robot, latency percentiles) and its
// output formats.

#include <gtest/gtest.h>

#include <google/protobuf/util/json_util.h>
#include <google/protobuf/util/message_differencer.h>

#include "cat/frame_printer.hpp"
#include "cat/frame_stats.hpp"
#include "frame_text/frame_text.hpp"
#include "support/random_frame.hpp"

namespace percept::cat {
namespace {

v1::Frame numbered(std::uint32_t robot, std::uint64_t n, Micros t_capture_us = 0, Micros t_sent_us = 0) {
  v1::Frame f;
  f.set_robot_id(robot);
  f.set_frame_number(n);
  f.set_t_capture_us(t_capture_us);
  f.set_t_sent_us(t_sent_us);
  return f;
}

TEST(CatStats, GapsArePerRobot) {
  FrameStats s;
  for (std::uint64_t n : {1, 2, 5, 6, 9}) s.add(numbered(3, n), 0);
  for (std::uint64_t n : {10, 11}) s.add(numbered(4, n), 0);
  EXPECT_EQ(s.frames(), 7u);
  EXPECT_EQ(s.missing(), 4u);  // 3, 4, 7, 8 of robot 3
  const auto& r3 = s.robots().at(3);
  EXPECT_EQ(r3.missing, 4u);
  EXPECT_EQ(r3.gaps, 2u);
  EXPECT_EQ(r3.last, 9u);
  EXPECT_EQ(s.robots().at(4).missing, 0u);
  EXPECT_EQ(s.summary().at(0), "frames=7 missing=4 robots=2");
  EXPECT_EQ(s.summary().at(1), "robot=3 frames=5 missing=4 gaps=2 late=0 restarts=0 last_frame=9");
}

TEST(CatStats, ALateFrameIsNoLongerMissingAndARestartStartsAgain) {
  FrameStats s;
  for (std::uint64_t n : {1, 3, 2}) s.add(numbered(1, n), 0);
  EXPECT_EQ(s.robots().at(1).missing, 0u);
  EXPECT_EQ(s.robots().at(1).late, 1u);
  s.add(numbered(1, 5000), 0);
  s.add(numbered(1, 1), 0);  // perceptd started again
  s.add(numbered(1, 2), 0);
  EXPECT_EQ(s.robots().at(1).restarts, 1u);
  EXPECT_EQ(s.robots().at(1).missing, 4996u);  // 4..4999
  EXPECT_EQ(s.robots().at(1).last, 2u);
}

TEST(CatStats, LatencyFromSentAndCapture) {
  FrameStats s;
  s.add(numbered(1, 1, 500, 1000), 3000);
  s.add(numbered(1, 2), 4000);  // no times: no samples
  EXPECT_EQ(s.from_sent().count(), 1u);
  EXPECT_EQ(s.from_sent().percentile(50), 2000);
  EXPECT_EQ(s.from_capture().percentile(99), 2500);
  EXPECT_EQ(s.summary().at(2), "latency_from_sent_ms p50=2.000 p99=2.000 samples=1");
}

TEST(CatStats, LatencyFromReceivedAndEachStagesTime) {
  FrameStats s;
  v1::Frame f = numbered(1, 1, 500, 1000);
  f.set_t_received_us(1400);
  auto* t = f.add_timings();
  t->set_stage("detect");
  t->set_duration_us(2500);
  s.add(f, 3000);
  EXPECT_EQ(s.from_received().percentile(50), 1600);
  ASSERT_EQ(s.stages().count("detect"), 1u);
  EXPECT_EQ(s.stages().at("detect").percentile(99), 2500);
  const auto lines = s.summary();
  EXPECT_EQ(lines.at(3), "latency_from_received_ms p50=1.600 p99=1.600 samples=1");
  EXPECT_EQ(lines.back(), "stage_ms stage=detect p50=2.500 p99=2.500 samples=1");
}

TEST(CatStats, NearestRankPercentiles) {
  LatencySamples s;
  EXPECT_FALSE(s.percentile(50));
  for (Micros ms = 100; ms >= 1; --ms) s.add(ms * 1000);
  EXPECT_EQ(s.percentile(50), 50'000);
  EXPECT_EQ(s.percentile(99), 99'000);
  EXPECT_EQ(s.percentile(100), 100'000);
}

TEST(CatStats, AReservoirPastItsSize) {
  LatencySamples s(10);
  for (Micros i = 1; i <= 1000; ++i) s.add(i);
  EXPECT_EQ(s.count(), 1000u);
  const auto p50 = s.percentile(50).value();
  EXPECT_GE(p50, 1);
  EXPECT_LE(p50, 1000);
  EXPECT_GT(s.percentile(100).value(), 10);  // later samples did replace early ones
}

TEST(CatPrinter, TextIsTheTextProtocol) {
  const auto f = testing::random_frame(4);
  EXPECT_EQ(format_frame(f, OutputFormat::kText, 0), frame_text::write(f));
}

TEST(CatPrinter, JsonReadsBackAsTheFrame) {
  const auto f = testing::random_frame(5);
  const auto line = format_frame(f, OutputFormat::kJson, 0);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_NE(line.find("\"t_capture_us\""), std::string::npos);
  v1::Frame back;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(line, &back).ok());
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(back, f));
  // Zero values are written too (robot 0 is a robot), 64-bit integers as strings.
  const auto zero = format_frame(numbered(0, 9), OutputFormat::kJson, 0);
  EXPECT_NE(zero.find("\"robot_id\":0"), std::string::npos) << zero;
  EXPECT_NE(zero.find("\"frame_number\":\"9\""), std::string::npos) << zero;
}

TEST(CatPrinter, TableRow) {
  auto f = numbered(3, 12, 1'000'000);
  auto* ball = f.add_objects();
  ball->set_kind(v1::BALL);
  ball->set_bearing_deg(3.24f);
  ball->set_range_cm(41.6f);
  EXPECT_EQ(format_frame(f, OutputFormat::kTable, 1'001'500), "    3       12     1.50  ball 3.2/42");
  EXPECT_EQ(format_frame(numbered(3, 13), OutputFormat::kTable, 0), "    3       13     0.00  -");
  EXPECT_EQ(output_format_from_name("json"), OutputFormat::kJson);
  EXPECT_FALSE(output_format_from_name("xml"));
}

TEST(CatPrinter, GridDrawsTheFreeSpace) {
  auto f = numbered(1, 7);
  EXPECT_EQ(format_frame(f, OutputFormat::kGrid, 0), "frame 7: no free-space grid (subscribe with --free-space)");
  auto* g = f.mutable_free_space();
  g->set_rows(2);
  g->set_cols(3);
  g->set_cells(std::string("\x00\x01\x02\x01\x01\x00", 6));
  g->mutable_interest()->set_cell(5);
  f.mutable_suggested_motion()->set_speed_cm_s(20);
  f.mutable_suggested_motion()->set_heading_deg(-5);
  EXPECT_EQ(format_frame(f, OutputFormat::kGrid, 0), "frame 7  motion 20.0 cm/s at -5.0 deg\n|#. |\n|..*|");
  EXPECT_EQ(output_format_from_name("grid"), OutputFormat::kGrid);
}

}  // namespace
}  // namespace percept::cat
