// Pipeline: stages in order, each timed into the frame, a switched-off one
// skipped, a throwing one counted while the next still runs; LatestFrame
// keeps only the newest image and counts the ones it replaced.
#include "pipeline/pipeline.hpp"

#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "pipeline/latest_frame.hpp"

namespace percept::pipeline {
namespace {

class Marker final : public Stage {
 public:
  Marker(std::string name, bool fail = false) : name_(std::move(name)), fail_(fail) {}
  std::string name() const override { return name_; }
  void process(FrameContext& c) override {
    if (fail_) throw std::runtime_error("broken on purpose");
    c.out.add_objects()->set_id(static_cast<std::uint32_t>(c.out.objects_size()));
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }

 private:
  std::string name_;
  bool fail_;
};

TEST(Pipeline, RunsEnabledStagesInOrderAndTimesEach) {
  Pipeline p;
  p.add(std::make_unique<Marker>("first"));
  p.add(std::make_unique<Marker>("off"), false);
  p.add(std::make_unique<Marker>("broken", true));
  p.add(std::make_unique<Marker>("last"));
  FrameContext c;
  p.run(c);
  ASSERT_EQ(c.out.timings_size(), 3);
  EXPECT_EQ(c.out.timings(0).stage(), "first");
  EXPECT_EQ(c.out.timings(1).stage(), "broken");
  EXPECT_EQ(c.out.timings(2).stage(), "last");
  EXPECT_GE(c.out.timings(0).duration_us(), 2000u);
  ASSERT_EQ(c.out.objects_size(), 2);  // first and last ran, the broken one added nothing
  const auto f = p.figures();
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].frames, 1u);
  EXPECT_EQ(f[1].frames, 0u);
  EXPECT_FALSE(f[1].enabled);
  EXPECT_EQ(f[2].errors, 1u);
  EXPECT_GE(f[3].mean_ms, 2.0);
  EXPECT_EQ(p.figures()[3].mean_ms, 0.0);  // the window starts again
}

capture::CameraFrame numbered(std::uint64_t n) {
  capture::CameraFrame f;
  f.number = n;
  return f;
}

TEST(LatestFrame, KeepsTheNewestAndCountsTheReplaced) {
  LatestFrame slot;
  EXPECT_FALSE(slot.take(std::chrono::milliseconds(1)));
  slot.put(numbered(1));
  slot.put(numbered(2));
  slot.put(numbered(3));
  const auto f = slot.take(std::chrono::milliseconds(1));
  ASSERT_TRUE(f);
  EXPECT_EQ(f->number, 3u);
  EXPECT_EQ(slot.dropped(), 2u);
  EXPECT_FALSE(slot.take(std::chrono::milliseconds(1)));
}

TEST(LatestFrame, AWaitingPutLosesNothing) {
  LatestFrame slot;
  std::vector<std::uint64_t> got;
  std::thread taker([&] {
    while (auto f = slot.take(std::chrono::seconds(5))) got.push_back(f->number);
  });
  for (std::uint64_t n = 1; n <= 50; ++n) slot.put(numbered(n), true);
  slot.close();
  taker.join();
  ASSERT_EQ(got.size(), 50u);
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], i + 1);
  EXPECT_EQ(slot.dropped(), 0u);
}

TEST(LatestFrame, CloseWakesAWaitingTaker) {
  LatestFrame slot;
  std::thread closer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    slot.close();
  });
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(slot.take(std::chrono::seconds(10)));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  closer.join();
}

}  // namespace
}  // namespace percept::pipeline
