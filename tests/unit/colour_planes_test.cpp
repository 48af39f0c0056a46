#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "vision/detector/channel.hpp"
#include "vision/detector/colour_planes.hpp"
#include "vision/haar/area_resize.hpp"
#include "vision/haar/compiled_cascade.hpp"
#include "vision/haar/cpu_features.hpp"

namespace percept::vision {
namespace {

struct Reference {
  cv::Mat grey, y, cr, cb;
};
Reference by_opencv(const cv::Mat& bgr) {
  Reference r;
  cv::cvtColor(bgr, r.grey, cv::COLOR_BGR2GRAY);
  cv::Mat ycc;
  cv::cvtColor(bgr, ycc, cv::COLOR_BGR2YCrCb);
  cv::extractChannel(ycc, r.y, 0);
  cv::extractChannel(ycc, r.cr, 1);
  cv::extractChannel(ycc, r.cb, 2);
  return r;
}

int differing(const cv::Mat& a, const cv::Mat& b) {
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(a.type(), CV_8UC1);
  return a.size() == b.size() ? cv::countNonZero(a != b) : -1;
}

TEST(ColourPlanes, EqualOpenCVsConversionsForEveryColour) {
  // 4096 x 4096 pixels: each of the 2^24 colours once.
  cv::Mat bgr(4096, 4096, CV_8UC3);
  auto* p = bgr.ptr<std::uint8_t>();
  for (int i = 0; i < (1 << 24); ++i) {
    p[3 * i] = static_cast<std::uint8_t>(i);
    p[3 * i + 1] = static_cast<std::uint8_t>(i >> 8);
    p[3 * i + 2] = static_cast<std::uint8_t>(i >> 16);
  }
  cv::Mat grey, cr, cb;
  colour_planes(bgr, grey, cr, cb);
  const Reference want = by_opencv(bgr);
  EXPECT_EQ(differing(grey, want.grey), 0);
  EXPECT_EQ(differing(cr, want.cr), 0);
  EXPECT_EQ(differing(cb, want.cb), 0);
  RecordProperty("vectorised", colour_planes_vectorised() ? "avx2" : "opencv");
}

TEST(ColourPlanes, ARegionOfOddWidthKeepsItsRowsApart) {
  // Widths that leave a remainder after the 16-pixel steps, rows that do
  // not follow each other in memory, and the frame's own size.
  cv::Mat frame(480, 640, CV_8UC3);
  cv::randu(frame, 0, 256);
  for (const cv::Rect r : {cv::Rect(3, 5, 37, 11), cv::Rect(0, 0, 15, 4), cv::Rect(17, 100, 1, 9), cv::Rect(0, 0, 640, 480)}) {
    const cv::Mat part = frame(r);
    cv::Mat grey, cr, cb;
    colour_planes(part, grey, cr, cb);
    const Reference want = by_opencv(part.clone());
    EXPECT_EQ(differing(grey, want.grey), 0) << r;
    EXPECT_EQ(differing(cr, want.cr), 0) << r;
    EXPECT_EQ(differing(cb, want.cb), 0) << r;
  }
}

TEST(FrameChannels, GivesEachChannelOfTheFrameItWasLastGiven) {
  cv::Mat first(48, 64, CV_8UC3), second(30, 50, CV_8UC3);
  cv::randu(first, 0, 256);
  cv::randu(second, 0, 256);
  FrameChannels channels(first);
  const Reference a = by_opencv(first);
  EXPECT_EQ(differing(channels.get(Channel::kCr), a.cr), 0);
  EXPECT_EQ(differing(channels.get(Channel::kGrey), a.grey), 0);
  EXPECT_EQ(differing(channels.get(Channel::kY), a.y), 0);
  EXPECT_EQ(differing(channels.get(Channel::kCb), a.cb), 0);
  channels.reset(second);
  const Reference b = by_opencv(second);
  EXPECT_EQ(differing(channels.get(Channel::kY), b.y), 0);
  EXPECT_EQ(differing(channels.get(Channel::kCb), b.cb), 0);
  EXPECT_EQ(differing(channels.get(Channel::kGrey), b.grey), 0);
  EXPECT_EQ(differing(channel_of(second, Channel::kCr), b.cr), 0);
}

// The shrunk planes are the planes area_resize'd, the quarter too though
// made from the half (odd sizes included), and are the new frame's after
// reset; a frame of planes gives them as well; Y has none.
TEST(FrameChannels, ShrunkPlanesAreTheFramesPlanesAreaResized) {
  for (const cv::Size size : {cv::Size(64, 48), cv::Size(643, 481), cv::Size(50, 30)}) {
    cv::Mat bgr(size, CV_8UC3);
    cv::randu(bgr, 0, 256);
    cv::GaussianBlur(bgr, bgr, {3, 3}, 1);
    FrameChannels channels(bgr);
    const Reference r = by_opencv(bgr);
    for (const auto& [c, plane] : {std::pair{Channel::kGrey, r.grey}, std::pair{Channel::kCr, r.cr}, std::pair{Channel::kCb, r.cb}}) {
      for (const int factor : {4, 2}) {
        cv::Mat want;
        area_resize(plane, want, {size.width / factor, size.height / factor});
        EXPECT_EQ(differing(channels.shrunk(c, factor), want), 0) << size << " by " << factor;
      }
    }
  }
  cv::Mat first(48, 64, CV_8UC3, cv::Scalar(10, 20, 30)), second(48, 64, CV_8UC3, cv::Scalar(200, 100, 50));
  FrameChannels channels(first);
  const int before = channels.shrunk(Channel::kGrey, 4).at<std::uint8_t>(0, 0);
  channels.reset(second);
  EXPECT_NE(channels.shrunk(Channel::kGrey, 4).at<std::uint8_t>(0, 0), before);
  EXPECT_EQ(channels.shrunk(Channel::kGrey, 4).at<std::uint8_t>(0, 0), by_opencv(second).grey.at<std::uint8_t>(0, 0));
  const Reference r = by_opencv(second);
  FrameChannels planes = FrameChannels::of_planes(r.grey, r.cr, r.cb);
  EXPECT_EQ(differing(planes.shrunk(Channel::kCb, 2), channels.shrunk(Channel::kCb, 2)), 0);
  EXPECT_THROW(channels.shrunk(Channel::kY, 2), std::invalid_argument);
  EXPECT_THROW(channels.shrunk(Channel::kGrey, 3), std::invalid_argument);
  EXPECT_THROW(FrameChannels::of_planes(r.grey, cv::Mat(10, 10, CV_8UC1), r.cb), std::invalid_argument);
}

}  // namespace
}  // namespace percept::vision

namespace percept::vision {
namespace {

TEST(CpuFeatures, TheEnvironmentTurnsTheAvx2PathsOff) {
  const bool off = std::getenv("PERCEPT_NO_AVX2") != nullptr;
#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
  EXPECT_EQ(avx2_enabled(), !off && __builtin_cpu_supports("avx2"));
  EXPECT_EQ(fma_enabled(), avx2_enabled() && __builtin_cpu_supports("fma") && f16c_supported());
#endif
  if (off) {
    EXPECT_FALSE(avx2_enabled());
    EXPECT_FALSE(fma_enabled());
    EXPECT_FALSE(colour_planes_vectorised());
    Cascade c;
    EXPECT_FALSE(CompiledCascade(c, 64).vectorised());
  }
}

}  // namespace
}  // namespace percept::vision
