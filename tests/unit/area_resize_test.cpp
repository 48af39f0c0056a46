#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "vision/haar/area_resize.hpp"
#include "vision/haar/cascade_trainer.hpp"

namespace percept::vision {
namespace {

// What windows of a frame hold: smooth shading, a few sharp-edged shapes,
// a little noise.
cv::Mat scene(cv::Size size, int seed) {
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  cv::Mat img(size, CV_8UC3);
  rng.fill(img, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(img, img, {0, 0}, 6);
  for (int i = 0; i < 6; ++i) {
    const cv::Point c(rng.uniform(0, size.width), rng.uniform(0, size.height));
    cv::circle(img, c, rng.uniform(10, size.height / 3), cv::Scalar(rng.uniform(0, 256), rng.uniform(0, 256), rng.uniform(0, 256)),
               cv::FILLED);
  }
  cv::Mat noise(size, CV_8UC3);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 12);
  return img + noise;
}

double mean_abs_difference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  return cv::mean(d.reshape(1))[0];
}

TEST(AreaResize, AveragesLikeOpenCVsAreaResizeAtAnyFactor) {
  const cv::Mat img = scene({400, 300}, 1);
  for (const cv::Size size : {cv::Size(200, 150), cv::Size(96, 96), cv::Size(36, 12), cv::Size(24, 24), cv::Size(390, 290)}) {
    cv::Mat ours, theirs;
    area_resize(img, ours, size);
    cv::resize(img, theirs, size, 0, 0, cv::INTER_AREA);
    ASSERT_EQ(ours.size(), size);
    EXPECT_LT(mean_abs_difference(ours, theirs), 3.0) << size;
  }
  cv::Mat same;
  area_resize(img, same, img.size());
  EXPECT_EQ(cv::countNonZero(same.reshape(1) != img.reshape(1)), 0);
}

TEST(AreaResize, AShrunkWindowPastTheEdgeReadsAsTheWholePaddedWindow) {
  const cv::Mat frame = scene({640, 480}, 2);
  const cv::Size reader(24, 24);
  for (const cv::Rect r : {cv::Rect(500, -120, 300, 300), cv::Rect(100, 100, 200, 200), cv::Rect(-40, 300, 120, 240)}) {
    cv::Mat direct, shrunk;
    area_resize(window_pixels(frame, r), direct, reader);
    area_resize(shrunk_window(frame, r, reader), shrunk, reader);
    EXPECT_LT(mean_abs_difference(direct, shrunk), 2.0) << r;
  }
  const cv::Rect small(10, 10, 40, 40);  // under 4x the reader: the pixels themselves
  EXPECT_EQ(shrunk_window(frame, small, reader).size(), small.size());
}

}  // namespace
}  // namespace percept::vision
