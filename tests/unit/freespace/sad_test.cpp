// The cell sums against brute force, and on a cell whose answer is known.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "freespace/sad.hpp"

namespace percept::freespace {
namespace {

TEST(CellSums, KnownTinyCell) {
  // One pixel of 3 bytes: carpet template 100, paint 200; the byte 210 is 10
  // beyond the box, the byte 90 is 10 below it, the byte 150 inside it.
  const cv::Mat cell(1, 1, CV_8UC3, cv::Scalar(210, 90, 150));
  const cv::Mat templ(1, 1, CV_8UC3, cv::Scalar(100, 100, 100));
  const CellSums s = cell_sums(cell, templ, cv::Vec3b(200, 200, 200), 5);
  EXPECT_EQ(s.sad, 110u + 10u + 50u);
  EXPECT_EQ(s.floor_sad, 10u + 10u + 0u);
  EXPECT_EQ(s.outliers, 2u);           // 10 > 5 twice
  EXPECT_EQ(s.carpet_outliers, 3u);    // 110, 10, 50 all > 5
  EXPECT_EQ(s.intensity, 210u + 90u + 150u);
  EXPECT_EQ(s.bytes, 3u);
  const CellSums bare = cell_sums(cell, templ, std::nullopt, 5);  // no paint: the box is the template
  EXPECT_EQ(bare.floor_sad, bare.sad);
  EXPECT_EQ(bare.outliers, 3u);
}

TEST(CellSums, FastEqualsBruteForceOnRandomCellsOfEveryWidth) {
  cv::RNG rng(7);
  for (int w : {1, 5, 16, 17, 64, 80, 81}) {
    cv::Mat image(70, 200, CV_8UC3), templ(68, w, CV_8UC3);
    rng.fill(image, cv::RNG::UNIFORM, 0, 256);
    rng.fill(templ, cv::RNG::UNIFORM, 0, 256);
    const cv::Mat cell = image(cv::Rect(3, 1, w, 68));  // a view, rows not contiguous
    for (const auto& paint : {std::optional<cv::Vec3b>{}, std::optional<cv::Vec3b>{{200, 40, 120}}}) {
      for (int cut : {0, 17, 255}) {
        for (int step : {1, 2, 3}) {
          const CellSums f = cell_sums(cell, templ, paint, static_cast<std::uint8_t>(cut), step);
          const CellSums r = cell_sums_reference(cell, templ, paint, static_cast<std::uint8_t>(cut), step);
          EXPECT_EQ(f.sad, r.sad) << w;
          EXPECT_EQ(f.floor_sad, r.floor_sad) << w;
          EXPECT_EQ(f.outliers, r.outliers) << w;
          EXPECT_EQ(f.carpet_outliers, r.carpet_outliers) << w;
          EXPECT_EQ(f.intensity, r.intensity) << w;
          EXPECT_EQ(f.bytes, r.bytes) << w;
        }
      }
    }
    // The paper's SAD, the plain way.
    cv::Mat diff;
    cv::absdiff(cell, templ, diff);
    const cv::Scalar total = cv::sum(diff);
    EXPECT_EQ(cell_sums(cell, templ, std::nullopt, 0).sad, static_cast<std::uint64_t>(total[0] + total[1] + total[2]));
  }
}

TEST(CellSums, MismatchedSizesAreAnError) {
  const cv::Mat a(4, 4, CV_8UC3, cv::Scalar(1)), b(4, 5, CV_8UC3, cv::Scalar(1));
  EXPECT_THROW(cell_sums(a, b, std::nullopt, 1), std::invalid_argument);
  const cv::Mat grey(4, 4, CV_8UC1, cv::Scalar(1));
  EXPECT_THROW(cell_sums(a, grey, std::nullopt, 1), std::invalid_argument);
  EXPECT_THROW(cell_sums(a, a, std::nullopt, 1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace percept::freespace
