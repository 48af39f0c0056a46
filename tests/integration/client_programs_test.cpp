// percept-cat and the Python client as processes, against FakePerceptd on
// 127.0.0.1: what they subscribe to, what they print, what percept-cat
// reports on exit, reconnection and UDP.

#include <gtest/gtest.h>

#include <google/protobuf/util/json_util.h>

#include "process/child_process.hpp"
#include "support/fake_perceptd.hpp"
#include "support/random_frame.hpp"

namespace percept {
namespace {

using namespace std::chrono_literals;
using testing::FakePerceptd;
using testing::FakePerceptdLog;

std::size_t subscribes(const FakePerceptdLog& log) {
  std::size_t n = 0;
  for (const auto& c : log.commands) n += c.has_subscribe();
  return n;
}

v1::Frame frame(std::uint64_t n) {
  auto f = testing::random_frame(n);
  f.set_frame_number(n);
  f.set_robot_id(3);
  return f;
}

// percept-cat with its stderr on stdout, so the test sees the summary too.
std::unique_ptr<process::ChildProcess> cat(const std::string& args) {
  return std::make_unique<process::ChildProcess>(
      std::vector<std::string>{"/bin/sh", "-c", std::string("exec \"") + PERCEPT_CAT + "\" " + args + " 2>&1"});
}

bool has_line(process::ChildProcess& p, const std::string& text, std::chrono::milliseconds timeout = 5s) {
  return p.wait_for([&](const std::string& l) { return l.find(text) != std::string::npos; }, timeout).has_value();
}

TEST(PerceptCat, PrintsJsonLinesAndReportsTheGaps) {
  FakePerceptd server;
  auto p = cat("127.0.0.1:" + std::to_string(server.proto_port()) + " --format json --count 3 --kinds ball");
  ASSERT_TRUE(server.wait_for([](const FakePerceptdLog& l) { return subscribes(l) == 1; }, 5s));
  const auto sub = server.log().commands.at(0).subscribe();
  ASSERT_EQ(sub.kinds_size(), 1);
  EXPECT_EQ(sub.kinds(0), v1::BALL);
  for (std::uint64_t n : {1, 2, 5}) server.publish(frame(n));
  ASSERT_TRUE(has_line(*p, "frames=3 missing=2 robots=1")) << ::testing::PrintToString(p->lines());
  EXPECT_TRUE(has_line(*p, "robot=3 frames=3 missing=2 gaps=1"));
  EXPECT_TRUE(has_line(*p, "latency_from_sent_ms p50="));
  EXPECT_EQ(p->finish(), 0);
  std::vector<std::uint64_t> numbers;
  for (const auto& line : p->lines()) {
    v1::Frame f;
    if (!line.starts_with("{")) continue;
    ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(line, &f).ok()) << line;
    numbers.push_back(f.frame_number());
  }
  EXPECT_EQ(numbers, (std::vector<std::uint64_t>{1, 2, 5}));
}

TEST(PerceptCat, ReconnectsOnTheTextWire) {
  FakePerceptd server;
  auto p = cat("127.0.0.1:" + std::to_string(server.text_port()) +
               " --wire text --count 2 --set client.backoff_min_s=0.02 --set client.backoff_max_s=0.1");
  ASSERT_TRUE(server.wait_for([](const FakePerceptdLog& l) { return subscribes(l) == 1; }, 5s));
  server.publish(frame(1));
  ASSERT_TRUE(has_line(*p, "(frame 1 "));
  server.close_all();
  ASSERT_TRUE(has_line(*p, "disconnected source="));
  server.reopen();
  ASSERT_TRUE(server.wait_for([](const FakePerceptdLog& l) { return subscribes(l) == 2; }, 5s));
  server.publish(frame(2));
  ASSERT_TRUE(has_line(*p, "frames=2 missing=0")) << ::testing::PrintToString(p->lines());
  EXPECT_TRUE(has_line(*p, "reconnects=1"));
  EXPECT_EQ(p->finish(), 0);
}

TEST(PerceptCat, ReceivesUdpAfterADatagramSubscription) {
  FakePerceptd server;
  auto p = cat("127.0.0.1:" + std::to_string(server.udp_port()) + " --udp 0 --format table --count 1");
  ASSERT_TRUE(server.wait_for([](const FakePerceptdLog& l) { return subscribes(l) == 1; }, 5s));
  EXPECT_EQ(server.log().commands.at(0).subscribe().transport(), v1::UDP);
  server.publish(frame(7));
  ASSERT_TRUE(has_line(*p, "frames=1 missing=0")) << ::testing::PrintToString(p->lines());
  EXPECT_TRUE(has_line(*p, "    3        7 "));  // the table row: robot, frame
  EXPECT_EQ(p->finish(), 0);
}

TEST(PerceptCat, HelpSettingsAndBadOptions) {
  auto help = cat("--help");
  EXPECT_TRUE(has_line(*help, "--multicast"));
  EXPECT_EQ(help->finish(), 0);
  auto config = cat("--print-config");
  EXPECT_TRUE(has_line(*config, "backoff_min_s: 0.1"));
  EXPECT_EQ(config->finish(), 0);
  auto bad = cat("--format xml");
  EXPECT_TRUE(has_line(*bad, "--format must be text, json, table or grid"));
  EXPECT_EQ(bad->finish(), 2);
}

TEST(PythonClient, PrintsFramesFromTheProtobufPort) {
  FakePerceptd server;
  process::ChildProcess p({PERCEPT_PYTHON, PERCEPT_PYTHON_CLIENT, "127.0.0.1", "--port",
                           std::to_string(server.proto_port()), "--count", "2", "--kinds", "ball,goal"});
  ASSERT_TRUE(server.wait_for([](const FakePerceptdLog& l) { return subscribes(l) == 1; }, 10s));
  const auto sub = server.log().commands.at(0).subscribe();
  ASSERT_EQ(sub.kinds_size(), 2);
  EXPECT_EQ(sub.kinds(1), v1::GOAL);
  server.publish(frame(41));
  server.publish(frame(42));
  EXPECT_TRUE(has_line(p, "frame_number: 41"));
  EXPECT_TRUE(has_line(p, "frame_number: 42"));
  EXPECT_EQ(p.finish(), 0);
}

}  // namespace
}  // namespace percept
