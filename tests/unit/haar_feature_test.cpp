#include <gtest/gtest.h>

#include <random>
#include <set>
#include <tuple>

#include "vision/haar/haar_feature.hpp"

namespace percept::vision {
namespace {

cv::Mat random_image(int w, int h, unsigned seed) {
  cv::Mat m(h, w, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0, 256);
  return m;
}

std::int64_t brute_sum(const cv::Mat& m, const cv::Rect& r) {
  std::int64_t s = 0;
  for (int y = r.y; y < r.y + r.height; ++y) {
    for (int x = r.x; x < r.x + r.width; ++x) s += m.at<std::uint8_t>(y, x);
  }
  return s;
}

TEST(IntegralImage, SumsMatchBruteForce) {
  const cv::Mat img = random_image(61, 47, 3);
  const IntegralImage ii(img);
  std::mt19937 rng(4);
  for (int i = 0; i < 500; ++i) {
    const int x = static_cast<int>(rng() % 61), y = static_cast<int>(rng() % 47);
    const int w = 1 + static_cast<int>(rng() % (61 - x)), h = 1 + static_cast<int>(rng() % (47 - y));
    const cv::Rect r(x, y, w, h);
    ASSERT_EQ(ii.sum(r), brute_sum(img, r));
    double sq = 0;
    for (int yy = y; yy < y + h; ++yy) {
      for (int xx = x; xx < x + w; ++xx) sq += img.at<std::uint8_t>(yy, xx) * img.at<std::uint8_t>(yy, xx);
    }
    ASSERT_DOUBLE_EQ(ii.squared_sum(r), sq);
    cv::Scalar mean, sd;
    cv::meanStdDev(img(r), mean, sd);
    ASSERT_NEAR(ii.stddev(r), sd[0], 1e-6);
  }
  EXPECT_THROW(IntegralImage(cv::Mat(4, 4, CV_8UC3)), std::invalid_argument);
  // Tables with longer rows than the image's, and an image inside a larger
  // one, give the same sums.
  const cv::Mat big = random_image(90, 70, 5);
  const cv::Mat inner = big(cv::Rect(7, 9, 61, 47));
  const IntegralImage wide(inner, 100);
  EXPECT_EQ(wide.stride(), 100);
  EXPECT_EQ(wide.size(), cv::Size(61, 47));
  for (int i = 0; i < 200; ++i) {
    const int x = static_cast<int>(rng() % 61), y = static_cast<int>(rng() % 47);
    const cv::Rect r(x, y, 1 + static_cast<int>(rng() % (61 - x)), 1 + static_cast<int>(rng() % (47 - y)));
    ASSERT_EQ(wide.sum(r), brute_sum(inner, r));
    cv::Mat sq;
    inner(r).convertTo(sq, CV_64F);
    ASSERT_DOUBLE_EQ(wide.squared_sum(r), cv::sum(sq.mul(sq))[0]);
  }
  EXPECT_THROW(IntegralImage(inner, 61), std::invalid_argument) << "a stride shorter than a row and its border";
  const IntegralImage none(cv::Mat(0, 5, CV_8UC1));
  EXPECT_EQ(none.size(), cv::Size(5, 0));
  EXPECT_EQ(none.sum(cv::Rect(0, 0, 5, 0)), 0);
}

TEST(HaarFeature, ValuesMatchBruteForceSumsOfTheWeightedRectangles) {
  const cv::Mat img = random_image(64, 48, 5);
  const IntegralImage ii(img);
  const auto features = enumerate_haar({20, 20}, all_haar_kinds());
  std::mt19937 rng(6);
  for (int i = 0; i < 2000; ++i) {
    const auto& f = features[rng() % features.size()];
    const cv::Point origin(static_cast<int>(rng() % 44), static_cast<int>(rng() % 28));
    double want = 0;
    for (int k = 0; k < f.count; ++k) want += f.rects[static_cast<std::size_t>(k)].weight * static_cast<double>(brute_sum(img, f.rects[static_cast<std::size_t>(k)].rect + origin));
    ASSERT_DOUBLE_EQ(f.value(ii, origin), want) << haar_kind_name(f.kind);
  }
}

TEST(HaarFeature, TemplatesRespondToTheContrastTheyDescribe) {
  // Dark left half, bright right half: an x2 edge across the boundary is
  // positive (its stand-out part is the right cell), a y2 edge is zero.
  cv::Mat img(8, 8, CV_8UC1, cv::Scalar(10));
  img(cv::Rect(4, 0, 4, 8)).setTo(200);
  const IntegralImage ii(img);
  EXPECT_EQ(make_haar(HaarKind::kEdgeX2, 0, 0, 4, 8).value(ii, {0, 0}), 4 * 8 * (200.0 - 10.0));
  EXPECT_EQ(make_haar(HaarKind::kEdgeY2, 0, 0, 8, 4).value(ii, {0, 0}), 0.0);
  // A bright spot in a dark surround: the centre-surround feature is 8 x the
  // contrast times the cell's area; a flat patch gives 0.
  cv::Mat spot(9, 9, CV_8UC1, cv::Scalar(20));
  spot(cv::Rect(3, 3, 3, 3)).setTo(220);
  const IntegralImage is(spot);
  EXPECT_EQ(make_haar(HaarKind::kCentreSurround, 0, 0, 3, 3).value(is, {0, 0}), 8.0 * 9 * (220 - 20));
  const IntegralImage flat(cv::Mat(9, 9, CV_8UC1, cv::Scalar(77)));
  for (HaarKind k : all_haar_kinds()) {
    const cv::Size c = haar_cells(k);
    EXPECT_EQ(make_haar(k, 0, 0, 9 / c.width, 9 / c.height).value(flat, {0, 0}), 0.0) << haar_kind_name(k);
  }
}

TEST(HaarFeature, EnumerationCoversEveryPositionAndScaleOnce) {
  const cv::Size win(24, 24);
  const auto all = enumerate_haar(win, all_haar_kinds());
  std::set<std::tuple<int, int, int, int, int>> seen;
  std::size_t expected = 0;
  for (HaarKind k : all_haar_kinds()) {
    const cv::Size c = haar_cells(k);
    // sum over template widths W = c.w * dx and heights H = c.h * dy of (24 - W + 1)(24 - H + 1)
    std::size_t nx = 0, ny = 0;
    for (int dx = 1; dx * c.width <= 24; ++dx) nx += static_cast<std::size_t>(24 - dx * c.width + 1);
    for (int dy = 1; dy * c.height <= 24; ++dy) ny += static_cast<std::size_t>(24 - dy * c.height + 1);
    expected += nx * ny;
  }
  EXPECT_EQ(all.size(), expected);
  for (const auto& f : all) {
    const cv::Rect outer = f.rects[0].rect;
    ASSERT_TRUE((outer & cv::Rect(0, 0, 24, 24)) == outer);
    ASSERT_TRUE(seen.insert({static_cast<int>(f.kind), outer.x, outer.y, outer.width, outer.height}).second);
  }
  EXPECT_EQ(enumerate_haar(win, {HaarKind::kEdgeX2}).size(), 43200u) << "the textbook count for x2 at 24x24";
}

}  // namespace
}  // namespace percept::vision

namespace percept::vision {
namespace {

// The squared-sum table wraps modulo 2^32 on a large bright image; window
// sums still come back exact.
TEST(IntegralImage, SquaredSumsStayExactWhereTheTableWraps) {
  const cv::Mat white(480, 640, CV_8UC1, cv::Scalar(255));
  const IntegralImage ii(white);
  const cv::Rect far_corner(600, 440, 40, 40);
  EXPECT_EQ(ii.squared_sum(far_corner), 1600.0 * 255 * 255);
  EXPECT_EQ(ii.sum(far_corner), 1600 * 255);
  EXPECT_EQ(ii.stddev(far_corner), 0.0);
}

}  // namespace
}  // namespace percept::vision
