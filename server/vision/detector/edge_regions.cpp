#include "vision/detector/edge_regions.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>

#include <opencv2/imgproc.hpp>

#include "vision/detector/posts.hpp"
#include "vision/haar/area_resize.hpp"
#include "vision/haar/cascade_trainer.hpp"

namespace percept::vision {
namespace {

constexpr int kFactor = 4;        // image px per plane px read
constexpr double kMinFill = 0.3;  // of its box: a region, not a thin line along the edge
constexpr double kMinAround = 75;  // mean grey just around it: not on a robot's dark body
constexpr int kMinDarkHeightPx = 24;
constexpr double kMinShown = 0.5;   // of a robot or ball: its width when cut at a side, its height at the top

// Every region of `mask` (255: in a region) that touches its left, top or
// right edge, each flood-filled from its first edge pixel with a label of
// its own (1..254; 255 is not yet seen): a fraction of labelling every
// region of the plane, which cv::connectedComponentsWithStats took 90 us
// for. `keep(label, box, area)` says which go out (in image pixels).
template <typename Keep>
std::vector<cv::Rect> regions_at_edge(cv::Mat& mask, Keep keep) {
  std::vector<cv::Rect> out;
  int label = 0;
  const auto region_at = [&](int x, int y) {
    if (label == 254 || mask.at<std::uint8_t>(y, x) != 255) return;
    cv::Rect b;
    const int area = cv::floodFill(mask, {x, y}, ++label, &b, 0, 0, 8);
    if (keep(label, b, area)) out.emplace_back(b.x * kFactor, b.y * kFactor, b.width * kFactor, b.height * kFactor);
  };
  for (int x = 0; x < mask.cols; ++x) region_at(x, 0);
  for (int y = 1; y < mask.rows; ++y) {
    region_at(0, y);
    region_at(mask.cols - 1, y);
  }
  return out;
}

// Whether region box `box` (plane pixels) of a plane of size `plane` is at
// least `min_height_px` tall (image pixels) and shows at least kMinShown
// of an object about as wide as tall: one at a side at least that share as
// wide as tall, one at the top at least that share as tall as wide.
bool shows_half(const cv::Rect& box, const cv::Size& plane, int min_height_px, bool taller_than_image) {
  if (box.height * kFactor < min_height_px) return false;
  const bool side = box.x == 0 || box.br().x == plane.width;
  // Cut by the top and the bottom too: taller than the image, of no known height.
  const bool tall = taller_than_image && box.y == 0 && box.br().y == plane.height;
  if (side && !tall && box.width < kMinShown * box.height) return false;
  return !(box.y == 0 && box.height < kMinShown * box.width);
}

// The part of region `label` of `mask` (box `b`) at the image's side up
// to where its bottom (lowest pixel of each column) drops by a quarter of
// the region's height or more below the part's own bottom (the lowest over
// the first half of the way there), in two columns running: see
// DarkEdgeSearch::pieces_behind.
std::optional<cv::Rect> piece_behind(const cv::Mat& mask, int label, const cv::Rect& b) {
  const bool left = b.x == 0, right = b.br().x == mask.cols;
  if (left == right || b.width < 3) return std::nullopt;
  // Per column, from the side: the region's lowest and highest row.
  std::vector<int> bottoms(static_cast<std::size_t>(b.width), -1), tops(bottoms.size(), b.br().y);
  for (std::size_t i = 0; i < bottoms.size(); ++i) {
    const int x = left ? b.x + static_cast<int>(i) : b.br().x - 1 - static_cast<int>(i);
    for (int y = b.y; y < b.br().y; ++y) {
      if (mask.at<std::uint8_t>(y, x) != label) continue;
      tops[i] = std::min(tops[i], y);
      bottoms[i] = y;
    }
  }
  const int drop = std::max(2, b.height / 4);
  for (std::size_t i = 2; i + 1 < bottoms.size(); ++i) {
    const int own = *std::max_element(bottoms.begin(), bottoms.begin() + static_cast<long>((i + 1) / 2));
    if (own < 0 || bottoms[i] <= own + drop || bottoms[i + 1] <= own + drop) continue;
    const int low = *std::max_element(bottoms.begin(), bottoms.begin() + static_cast<long>(i));
    const int high = *std::min_element(tops.begin(), tops.begin() + static_cast<long>(i));
    const int width = static_cast<int>(i);
    return cv::Rect(left ? b.x : b.br().x - width, high, width, low - high + 1);
  }
  return std::nullopt;
}

// The regions of `mask` at its edge that shows_half, and with `pieces`
// their piece_behind that does.
std::vector<cv::Rect> half_shown_regions(cv::Mat& mask, int min_height_px, bool taller_than_image, bool pieces) {
  std::vector<cv::Rect> behind;
  auto out = regions_at_edge(mask, [&](int label, const cv::Rect& box, int area) {
    if (pieces) {
      const auto piece = piece_behind(mask, label, box);
      if (piece && shows_half(*piece, mask.size(), min_height_px, false)) {
        behind.emplace_back(piece->x * kFactor, piece->y * kFactor, piece->width * kFactor, piece->height * kFactor);
      }
    }
    return area >= kMinFill * box.area() && shows_half(box, mask.size(), min_height_px, taller_than_image);
  });
  out.insert(out.end(), behind.begin(), behind.end());
  return out;
}

// The windows a cascade of window `window` and crop margin `margin` would
// have had on `regions`: each one's object_crop, which may pass the edge.
std::vector<cv::Rect> windows_on(const std::vector<cv::Rect>& regions, cv::Size image, cv::Size window, double margin) {
  const double aspect = static_cast<double>(window.width) / window.height;
  std::vector<cv::Rect> out;
  for (const cv::Rect& box : regions) {
    if (const auto w = object_crop(box, {box.x + box.width / 2, box.y + box.height / 2}, margin, image, 1.0, aspect)) {
      out.push_back(*w);
    }
  }
  return out;
}

}  // namespace

std::vector<cv::Rect> edge_regions(FrameChannels& planes, Channel chroma, int min_height_px) {
  std::vector<cv::Rect> out;
  const cv::Mat& plane = planes.shrunk(chroma, kFactor);
  if (plane.cols < 2 || plane.rows < 2) return out;
  thread_local cv::Mat mask;
  for (const bool above : {false, true}) {
    colour_mask(plane, above, mask);
    const auto keep = [&](int label, const cv::Rect& b, int area) {
      if (b.height * kFactor < min_height_px || area < kMinFill * b.area()) return false;
      return !on_dark_body(mask, label, b, planes.shrunk(Channel::kGrey, kFactor));
    };
    const auto found = regions_at_edge(mask, keep);
    out.insert(out.end(), found.begin(), found.end());
  }
  return out;
}

void colour_mask(const cv::Mat& chroma, bool above, cv::Mat& mask) {
  if (above) {
    cv::threshold(chroma, mask, 128 + kMinColourChroma - 1, 255, cv::THRESH_BINARY);
  } else {
    cv::threshold(chroma, mask, 128 - kMinColourChroma, 255, cv::THRESH_BINARY_INV);
  }
}

cv::Rect component_box(const cv::Mat& stats, int i) {
  return {stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP), stats.at<int>(i, cv::CC_STAT_WIDTH),
          stats.at<int>(i, cv::CC_STAT_HEIGHT)};
}

cv::Rect ring_around(const cv::Mat& labels, int label, const cv::Rect& box, cv::Mat& ring) {
  // Read in the region's box and two pixels more.
  thread_local cv::Mat region;
  const cv::Rect near = cv::Rect(box.x - 2, box.y - 2, box.width + 4, box.height + 4) & cv::Rect({0, 0}, labels.size());
  cv::compare(labels(near), label, region, cv::CMP_EQ);
  cv::dilate(region, ring, cv::Mat(), {-1, -1}, 2, cv::BORDER_CONSTANT, cv::Scalar(0));
  ring &= ~region;
  return near;
}

bool on_dark_body(const cv::Mat& labels, int label, const cv::Rect& box, const cv::Mat& grey) {
  CV_Assert(grey.type() == CV_8UC1 && grey.size() == labels.size());
  thread_local cv::Mat around;
  const cv::Rect near = ring_around(labels, label, box, around);
  return cv::countNonZero(around) > 0 && cv::mean(grey(near), around)[0] < kMinAround;
}

std::vector<cv::Rect> edge_regions(const cv::Mat& chroma, const cv::Mat& grey, int min_height_px) {
  FrameChannels planes = FrameChannels::of_planes(grey, {}, chroma);
  return edge_regions(planes, Channel::kCb, min_height_px);
}

std::vector<cv::Rect> edge_region_windows(FrameChannels& planes, Channel chroma, cv::Size window, double margin) {
  return windows_on(edge_regions(planes, chroma, 2 * window.height), planes.get(chroma).size(), window, margin);
}

std::vector<cv::Rect> edge_region_windows(const cv::Mat& chroma, const cv::Mat& grey, cv::Size window, double margin) {
  FrameChannels planes = FrameChannels::of_planes(grey, {}, chroma);
  return edge_region_windows(planes, Channel::kCb, window, margin);
}

std::vector<cv::Rect> dark_edge_regions(FrameChannels& planes, DarkEdgeSearch search) {
  const cv::Mat &g = planes.shrunk(Channel::kGrey, kFactor), &r = planes.shrunk(Channel::kCr, kFactor),
                &b = planes.shrunk(Channel::kCb, kFactor);
  CV_Assert(r.size() == g.size() && b.size() == g.size());
  const cv::Size small = g.size();
  if (small.width < 2 || small.height < 2) return {};
  thread_local cv::Mat mask;
  mask.create(small, CV_8UC1);
  for (int y = 0; y < small.height; ++y) {
    const std::uint8_t *pg = g.ptr<std::uint8_t>(y), *pr = r.ptr<std::uint8_t>(y), *pb = b.ptr<std::uint8_t>(y);
    std::uint8_t* pm = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < small.width; ++x) {
      pm[x] = body_pixel(pg[x], pr[x], pb[x]) ? 255 : 0;
    }
  }
  if (search.bridge_posts) bridge_posts(mask, b, kMaxPostPx / kFactor);
  return half_shown_regions(mask, kMinDarkHeightPx, search.taller_than_image, search.pieces_behind);
}

std::vector<cv::Rect> dark_edge_regions(const cv::Mat& grey, const cv::Mat& cr, const cv::Mat& cb, DarkEdgeSearch search) {
  FrameChannels planes = FrameChannels::of_planes(grey, cr, cb);
  return dark_edge_regions(planes, search);
}

std::vector<cv::Rect> dark_edge_region_windows(FrameChannels& planes, cv::Size window, double margin, DarkEdgeSearch search) {
  return windows_on(dark_edge_regions(planes, search), planes.get(Channel::kGrey).size(), window, margin);
}

std::vector<cv::Rect> dark_edge_region_windows(const cv::Mat& grey, const cv::Mat& cr, const cv::Mat& cb, cv::Size window,
                                               double margin, DarkEdgeSearch search) {
  FrameChannels planes = FrameChannels::of_planes(grey, cr, cb);
  return dark_edge_region_windows(planes, window, margin, search);
}

std::vector<cv::Rect> bright_edge_regions(FrameChannels& planes, Channel chroma, int min_height_px) {
  const cv::Mat& plane = planes.shrunk(chroma, kFactor);
  if (plane.cols < 2 || plane.rows < 2) return {};
  thread_local cv::Mat mask;
  colour_mask(plane, true, mask);
  return half_shown_regions(mask, min_height_px, false, false);
}

std::vector<cv::Rect> bright_edge_regions(const cv::Mat& chroma, int min_height_px) {
  FrameChannels planes = FrameChannels::of_planes({}, chroma, {});
  return bright_edge_regions(planes, Channel::kCr, min_height_px);
}

std::vector<cv::Rect> bright_edge_region_windows(FrameChannels& planes, Channel chroma, cv::Size window, double margin) {
  return windows_on(bright_edge_regions(planes, chroma, window.height), planes.get(chroma).size(), window, margin);
}

std::vector<cv::Rect> bright_edge_region_windows(const cv::Mat& chroma, cv::Size window, double margin) {
  FrameChannels planes = FrameChannels::of_planes({}, chroma, {});
  return bright_edge_region_windows(planes, Channel::kCr, window, margin);
}

std::vector<cv::Rect> edge_candidates(Refine refine, Channel channel, FrameChannels& planes, cv::Size window, double margin,
                                      DarkEdgeSearch search) {
  switch (refine) {
    case Refine::kColour:
      return edge_region_windows(planes, channel, window, margin);
    case Refine::kBlob:
      return bright_edge_region_windows(planes, channel, window, margin);
    case Refine::kDarkBlob:
      return dark_edge_region_windows(planes, window, margin, search);
    case Refine::kNone:
      break;
  }
  return {};
}

}  // namespace percept::vision
