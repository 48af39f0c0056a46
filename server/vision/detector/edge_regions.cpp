#include "vision/detector/edge_regions.hpp"

#include <cstdint>

#include <opencv2/imgproc.hpp>

#include "vision/haar/area_resize.hpp"
#include "vision/haar/cascade_trainer.hpp"

namespace percept::vision {
namespace {

constexpr int kFactor = 4;        // image px per plane px read
constexpr int kMinChroma = 30;    // off neutral, as box refinement's refine_colour
constexpr double kMinFill = 0.3;  // of its box: a region, not a thin line along the edge
constexpr double kMinAround = 75;  // mean grey just around it: not on a robot's dark body

}  // namespace

std::vector<cv::Rect> edge_regions(const cv::Mat& chroma, const cv::Mat& grey, int min_height_px) {
  CV_Assert(chroma.type() == CV_8UC1 && grey.type() == CV_8UC1 && grey.size() == chroma.size());
  std::vector<cv::Rect> out;
  const cv::Size small(chroma.cols / kFactor, chroma.rows / kFactor);
  if (small.width < 2 || small.height < 2) return out;
  thread_local cv::Mat plane, grey_small, mask;
  area_resize(chroma, plane, small);
  bool have_grey = false;
  for (const bool above : {false, true}) {
    if (above) {
      cv::threshold(plane, mask, 128 + kMinChroma - 1, 255, cv::THRESH_BINARY);
    } else {
      cv::threshold(plane, mask, 128 - kMinChroma, 255, cv::THRESH_BINARY_INV);
    }
    // Only the regions that touch the edge, each flood-filled from its
    // first edge pixel with a label of its own (1..254; 255 is not yet
    // seen): a fraction of labelling every region of the plane, which
    // cv::connectedComponentsWithStats took 90 us for.
    int label = 0;
    const auto region_at = [&](int x, int y) {
      if (label == 254 || mask.at<std::uint8_t>(y, x) != 255) return;
      cv::Rect b;
      const int area = cv::floodFill(mask, {x, y}, ++label, &b, 0, 0, 8);
      if (b.height * kFactor < min_height_px || area < kMinFill * b.area()) return;
      if (!have_grey) area_resize(grey, grey_small, small);
      have_grey = true;
      if (on_dark_body(mask, label, b, grey_small)) return;
      out.emplace_back(b.x * kFactor, b.y * kFactor, b.width * kFactor, b.height * kFactor);
    };
    for (int x = 0; x < small.width; ++x) region_at(x, 0);
    for (int y = 1; y < small.height; ++y) {
      region_at(0, y);
      region_at(small.width - 1, y);
    }
  }
  return out;
}

bool on_dark_body(const cv::Mat& labels, int label, const cv::Rect& box, const cv::Mat& grey) {
  CV_Assert(grey.type() == CV_8UC1 && grey.size() == labels.size());
  // Read in the region's box and two pixels more.
  thread_local cv::Mat region, around;
  const cv::Rect near = cv::Rect(box.x - 2, box.y - 2, box.width + 4, box.height + 4) & cv::Rect({0, 0}, labels.size());
  cv::compare(labels(near), label, region, cv::CMP_EQ);
  cv::dilate(region, around, cv::Mat(), {-1, -1}, 2, cv::BORDER_CONSTANT, cv::Scalar(0));
  around &= ~region;
  return cv::countNonZero(around) > 0 && cv::mean(grey(near), around)[0] < kMinAround;
}

std::vector<cv::Rect> edge_region_windows(const cv::Mat& chroma, const cv::Mat& grey, cv::Size window, double margin) {
  const double aspect = static_cast<double>(window.width) / window.height;
  std::vector<cv::Rect> out;
  for (const cv::Rect& box : edge_regions(chroma, grey, 2 * window.height)) {
    if (const auto w = object_crop(box, {box.x + box.width / 2, box.y + box.height / 2}, margin, chroma.size(), 1.0, aspect)) {
      out.push_back(*w);
    }
  }
  return out;
}

}  // namespace percept::vision
