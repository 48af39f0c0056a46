#include "vision/detector/marker_windows.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <opencv2/imgproc.hpp>

#include "vision/detector/edge_regions.hpp"
#include "vision/haar/area_resize.hpp"
#include "vision/haar/cascade_trainer.hpp"

namespace percept::vision {
namespace {

constexpr int kFactor = 2;      // image px per plane px read
constexpr int kMinArea = 3;     // plane px: a marker 12 image px in view or more
constexpr int kMinWallRows = 4;  // plane px: a wall twice a flat marker's height or more

// The markers among the regions of the half-size masks `mask_of(above,
// mask)` makes, blue (above neutral) and yellow apart; a colour whose
// mask_of returns false is not searched.
template <typename MaskOf>
std::vector<cv::Rect> markers_in(FrameChannels& planes, MaskOf mask_of) {
  const cv::Mat& c = planes.shrunk(Channel::kCb, kFactor);
  const cv::Size small = c.size();
  if (small.width < 2 || small.height < 2) return {};
  thread_local cv::Mat off, mask, around, neutral;
  cv::absdiff(c, cv::Scalar::all(128), off);
  std::vector<cv::Rect> out;
  const auto found = [&](const cv::Rect& b) { out.emplace_back(b.x * kFactor, b.y * kFactor, b.width * kFactor, b.height * kFactor); };
  int label = 0;
  const auto is_marker = [&](int l, const cv::Rect& b, int area) {
    if (area < kMinArea || b.width < b.height) return false;
    // One cut by the image's edge is of no known width.
    if (b.x == 0 || b.y == 0 || b.br().x == small.width || b.br().y == small.height) return false;
    const cv::Mat& g = planes.shrunk(Channel::kGrey, kFactor);  // made on first use: most frames hold no marker candidate
    const cv::Rect near = ring_around(mask, l, b, around);
    // The ring's neutral pixels, most of it, are a face: grey enough.
    cv::compare(off(near), kMaxFaceChroma, neutral, cv::CMP_LT);
    neutral &= around;
    const int ring = cv::countNonZero(around), face = cv::countNonZero(neutral);
    return ring > 0 && face * 2 >= ring && cv::mean(g(near), neutral)[0] < kMaxFaceGrey;
  };
  // A region that is no marker may be a marker joined to a goal's wall or
  // post of its colour, before or behind the robot: the wall is tall, the
  // marker flat, so the region's columns at least half its height tall are
  // the wall's. Without them, each piece left is tried as a marker.
  const auto split_walls = [&](int l, const cv::Rect& b) {
    if (b.height < kMinWallRows) return;
    thread_local cv::Mat piece, columns, labels, stats, centroids;
    cv::compare(mask(b), l, piece, cv::CMP_EQ);
    cv::reduce(piece, columns, 0, cv::REDUCE_SUM, CV_32S);  // 255 a pixel
    thread_local std::vector<bool> wall;
    wall.assign(static_cast<std::size_t>(b.width), false);
    int walls = 0;
    for (int x = 0; x < b.width; ++x) {
      wall[static_cast<std::size_t>(x)] = columns.at<int>(0, x) / 255 * 2 >= b.height;
      walls += wall[static_cast<std::size_t>(x)];
    }
    if (walls == 0 || walls == b.width) return;
    for (int y = 0; y < piece.rows; ++y) {
      std::uint8_t* row = piece.ptr<std::uint8_t>(y);
      for (int x = 0; x < b.width; ++x) {
        if (wall[static_cast<std::size_t>(x)]) row[x] = 0;
      }
    }
    const int n = cv::connectedComponentsWithStats(piece, labels, stats, centroids, 8, CV_32S);
    for (int i = 1; i < n && label < 254; ++i) {
      const cv::Rect p = component_box(stats, i) + b.tl();
      mask(b).setTo(++label, labels == i);
      if (is_marker(label, p, stats.at<int>(i, cv::CC_STAT_AREA))) found(p);
    }
  };
  // Blue (above neutral) and yellow (below) apart: a marker of one colour
  // beside a goal's post of the other is a region of its own.
  for (const bool above : {true, false}) {
    if (!mask_of(above, mask)) continue;
    // Each region flood-filled from its first pixel with a label of its
    // own (1..254): a frame has a few colourful regions, and finding and
    // filling them costs a fraction of labelling the whole plane
    // (cv::connectedComponentsWithStats: 0.4 ms).
    label = 0;
    for (int y = 0; y < small.height && label < 254; ++y) {
      const std::uint8_t* row = mask.ptr<std::uint8_t>(y);
      for (int x = 0; label < 254; ++x) {
        const void* next = std::memchr(row + x, 255, static_cast<std::size_t>(small.width - x));
        if (next == nullptr) break;
        x = static_cast<int>(static_cast<const std::uint8_t*>(next) - row);
        cv::Rect b;
        const int area = cv::floodFill(mask, {x, y}, ++label, &b, 0, 0, 8);
        if (is_marker(label, b, area)) {
          found(b);
        } else {
          split_walls(label, b);
        }
      }
    }
  }
  return out;
}

}  // namespace

std::vector<cv::Rect> marker_regions(const cv::Mat& cb, const cv::Mat& grey) {
  FrameChannels planes = FrameChannels::of_planes(grey, {}, cb);
  return marker_regions(planes);
}

std::vector<cv::Rect> marker_regions(FrameChannels& planes) {
  const cv::Mat& c = planes.shrunk(Channel::kCb, kFactor);
  return markers_in(planes, [&c](bool above, cv::Mat& mask) {
    colour_mask(c, above, mask);
    return true;
  });
}

std::vector<cv::Rect> thin_marker_regions(FrameChannels& planes, const std::vector<cv::Rect>& markers) {
  const cv::Mat& cb = planes.get(Channel::kCb);
  const cv::Size small = planes.shrunk(Channel::kCb, kFactor).size();
  std::vector<cv::Rect> out;
  const auto blue_of_any_four = [&](bool above, cv::Mat& mask) {
    if (!above) return false;
    // A half-size pixel is blue if any of its four is: their blue mask's
    // 2x2 average is not 0. (By OpenCV's threshold and area resize: a
    // loop taking the greatest of the four took nearly three times as long.)
    thread_local cv::Mat full, pooled;
    colour_mask(cb, true, full);
    area_resize(full, pooled, small);
    cv::threshold(pooled, mask, 0, 255, cv::THRESH_BINARY);
    return true;
  };
  for (const cv::Rect& t : markers_in(planes, blue_of_any_four)) {
    if (std::none_of(markers.begin(), markers.end(), [&t](const cv::Rect& m) { return (m & t).area() > 0; })) out.push_back(t);
  }
  return out;
}

std::vector<cv::Rect> marker_windows(const std::vector<cv::Rect>& markers, cv::Size image, double share,
                                     const GroundPrior* prior, cv::Size window, double margin) {
  std::vector<cv::Rect> out;
  if (share <= 0) return out;
  const double aspect = static_cast<double>(window.width) / window.height;
  for (const cv::Rect& m : markers) {
    const double width = m.width / share, face = m.height / share;
    const double cx = m.x + m.width / 2.0, top = m.y + m.height / 2.0 - face / 2;
    double bottom = top + width;
    if (prior) {
      // Box heights grow down the image slower than the rows do: the first
      // row at which the box reaches a standing robot's height.
      for (int row = static_cast<int>(std::ceil(top)) + 1; row < 2 * image.height; ++row) {
        const auto range = prior->height_range(row);
        if (range && row - top >= (range->first + range->second) / 2) {
          bottom = row;
          break;
        }
      }
    }
    const cv::Rect box(cv::Point(static_cast<int>(std::lround(cx - width / 2)), static_cast<int>(std::lround(top))),
                       cv::Point(static_cast<int>(std::lround(cx + width / 2)), static_cast<int>(std::lround(bottom))));
    if (box.width < 4 || box.height < 4) continue;
    if (const auto w = object_crop(box, {box.x + box.width / 2, box.y + box.height / 2}, margin, image, 1.0, aspect)) {
      out.push_back(*w);
    }
  }
  return out;
}

}  // namespace percept::vision
