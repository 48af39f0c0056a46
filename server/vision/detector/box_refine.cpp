#include "vision/detector/box_refine.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "settings/choice.hpp"
#include "vision/detector/edge_regions.hpp"
#include "vision/detector/posts.hpp"
#include "vision/haar/area_resize.hpp"

namespace percept::vision {
namespace {

// Grey levels between the object's and the background's mean (the ball in
// Cr is 60..90 above the carpet; a white line 20).
constexpr double kMinContrast = 30;
// Below neutral in Cb lie yellow and the green carpet too (Cb 105 +- 3 at
// every illumination): a window of carpet with a robot's yellow marker in
// it comes to about 30 off, and grew over the whole carpet. Yellow goals
// are 47-66 off.
constexpr double kMinChromaBelow = 40;

// A window's part inside the image, at most kMaxSide px a side: halved (by
// area_resize) as often as it takes. The regions are found there and
// their boxes scaled back: a robot seen close, a 300 px window, comes out
// within a pixel at a quarter of the cost. (At 96 px, two goals of the
// 259 held-out ones lost IoU 0.5.)
constexpr int kMaxSide = 160;
struct Shrunk {
  cv::Mat pixels;
  cv::Point origin;  // of the part, in the image
  int factor = 1;    // image px per shrunk px
  cv::Rect to_image(const cv::Rect& r) const { return {r.x * factor + origin.x, r.y * factor + origin.y, r.width * factor, r.height * factor}; }
  cv::Point to_shrunk(cv::Point p) const { return {(p.x - origin.x) / factor, (p.y - origin.y) / factor}; }
  // At least a pixel each way, inside the shrunk pixels.
  cv::Rect to_shrunk(const cv::Rect& r) const {
    return cv::Rect(to_shrunk(r.tl()), cv::Size(std::max(1, r.width / factor), std::max(1, r.height / factor))) &
           cv::Rect({0, 0}, pixels.size());
  }
};

Shrunk shrunk_part(const cv::Mat& channel, const cv::Rect& roi) {
  Shrunk s;
  s.origin = roi.tl();
  while (std::max(roi.width, roi.height) > kMaxSide * s.factor) s.factor *= 2;
  if (s.factor == 1) {
    s.pixels = channel(roi);
  } else {
    area_resize(channel(roi), s.pixels, {std::max(1, roi.width / s.factor), std::max(1, roi.height / s.factor)});
  }
  return s;
}

}  // namespace

Refine parse_refine(const std::string& name) {
  return settings::parse_choice<Refine>(
      name, {{"none", Refine::kNone}, {"blob", Refine::kBlob}, {"dark_blob", Refine::kDarkBlob}, {"colour", Refine::kColour}},
      "box refinement");
}

std::optional<cv::Rect> refine_blob(const cv::Mat& channel, const cv::Rect& window, const cv::Rect& box, bool dark,
                                    const cv::Mat& cb) {
  const cv::Rect roi = window & cv::Rect({0, 0}, channel.size());
  if (roi.width < 4 || roi.height < 4) return std::nullopt;
  const Shrunk part = shrunk_part(channel, roi);
  const cv::Mat& px = part.pixels;
  cv::Mat mask, labels, stats, centroids;
  cv::threshold(px, mask, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  // Otsu splits anything, noise too: the two parts must differ clearly.
  if (cv::mean(px, mask)[0] - cv::mean(px, ~mask)[0] < kMinContrast) return std::nullopt;
  if (dark) mask = ~mask;
  if (dark && !cb.empty()) bridge_posts(mask, shrunk_part(cb, roi).pixels, static_cast<int>(kMaxPostShare * mask.cols));
  const cv::Point centre = part.to_shrunk({window.x + window.width / 2, window.y + window.height / 2});
  cv::Rect found;
  if (cv::Rect({0, 0}, px.size()).contains(centre) && mask.at<std::uint8_t>(centre) != 0) {
    // The region at the centre, by a flood fill from there: the same box
    // as labelling every region, at a fraction of the cost.
    cv::floodFill(mask, centre, 128, &found, 0, 0, 8);
  } else {  // the centre is background: the largest bright region over the box
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    const cv::Rect box_in_part = part.to_shrunk(box);
    int area = 0;
    for (int i = 1; i < n; ++i) {
      if ((component_box(stats, i) & box_in_part).area() > 0 && stats.at<int>(i, cv::CC_STAT_AREA) > area) {
        area = stats.at<int>(i, cv::CC_STAT_AREA);
        found = component_box(stats, i);
      }
    }
  }
  if (found.empty()) return std::nullopt;
  const cv::Rect r = part.to_image(found) & roi;
  const double inter = (r & box).area();
  if (inter < 0.3 * (r.area() + box.area() - inter)) return std::nullopt;
  return r;
}

// A bottom a little higher in the free columns is the bottom edge's curve
// (lowest in the middle of the body), and the threshold eating its edge in
// bright light; a body in front takes far more (a third to a half of the
// box in the first held-out set's cases).
constexpr double kMinTrim = 0.9;

cv::Rect trim_behind(const cv::Mat& grey, const cv::Rect& box, const std::vector<cv::Rect>& in_front) {
  const cv::Rect b = box & cv::Rect({0, 0}, grey.size());
  std::vector<int> free_columns;
  for (int x = b.x; x < b.br().x; ++x) {
    const bool covered = std::any_of(in_front.begin(), in_front.end(), [&](const cv::Rect& f) {
      return x >= f.x && x < f.br().x && f.y < b.br().y && f.br().y > b.y;
    });
    if (!covered) free_columns.push_back(x);
  }
  if (b.empty() || free_columns.size() * 5 < static_cast<std::size_t>(b.width)) return box;
  const std::size_t enough = std::max<std::size_t>(1, free_columns.size() / 5);
  for (int y = b.br().y - 1; y > b.y; --y) {
    const std::uint8_t* row = grey.ptr<std::uint8_t>(y);
    std::size_t dark = 0;
    for (const int x : free_columns) dark += row[x] < kMaxDarkGrey;
    if (dark < enough) continue;
    const int height = y + 1 - box.y;
    return height < kMinTrim * box.height ? cv::Rect(box.x, box.y, box.width, height) : box;
  }
  return box;
}

bool orange_middle(const cv::Mat& cr, const cv::Rect& box) {
  const cv::Rect middle = cv::Rect(box.x + box.width / 4, box.y + box.height / 4, std::max(1, box.width / 2),
                                   std::max(1, box.height / 2)) &
                          cv::Rect({0, 0}, cr.size());
  return !middle.empty() && cv::mean(cr(middle))[0] > kMaxYellowCr;
}

std::optional<cv::Rect> refine_colour(const cv::Mat& chroma, const cv::Rect& window, const cv::Mat& grey, const cv::Mat& red) {
  FrameChannels planes = FrameChannels::of_planes(grey, red, chroma);
  return refine_colour(planes, Channel::kCb, window, !grey.empty(), !red.empty());
}

std::optional<cv::Rect> refine_colour(FrameChannels& planes, Channel chroma_channel, const cv::Rect& window, bool markers_apart,
                                      bool orange_apart, const std::vector<cv::Rect>& robots) {
  const cv::Mat& chroma = planes.get(chroma_channel);
  const cv::Rect roi = window & cv::Rect({0, 0}, chroma.size());
  if (roi.width < 4 || roi.height < 4) return std::nullopt;
  const Shrunk part = shrunk_part(chroma, roi);
  const cv::Mat& c = part.pixels;
  cv::Mat high, low;
  const double split = cv::threshold(c, high, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  low = ~high;
  const double mean_high = cv::mean(c, high)[0], mean_low = cv::mean(c, low)[0];
  if (mean_high - mean_low < kMinContrast) return std::nullopt;
  const bool high_is_colour = mean_high - 128 > 128 - mean_low;
  if (high_is_colour ? mean_high - 128 < kMinColourChroma : 128 - mean_low < kMinChromaBelow) return std::nullopt;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(high_is_colour ? high : low, labels, stats, centroids, 8, CV_32S);
  int largest = 0;
  for (int i = 1; i < n; ++i) largest = std::max(largest, stats.at<int>(i, cv::CC_STAT_AREA));
  cv::Rect box;
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) * 5 < largest) continue;  // specks
    box |= component_box(stats, i);
  }
  if (box.empty()) return std::nullopt;
  box = part.to_image(box) & roi;
  // The window may show only part of the object (a goal seen close or from
  // the side is wider than any window): the regions clearly of the same
  // colour (half-way from the split to the colour's mean: the carpet, near
  // the split in bright light, must not join) that the box touches, over
  // the whole image at a quarter of its size, extend it.
  Shrunk quarter;
  quarter.factor = 4;
  quarter.pixels = planes.shrunk(chroma_channel, quarter.factor);
  cv::Mat colour;
  const double clearly = (split + (high_is_colour ? mean_high : mean_low)) / 2;
  cv::threshold(quarter.pixels, colour, clearly, 255, high_is_colour ? cv::THRESH_BINARY : cv::THRESH_BINARY_INV);
  const int m = cv::connectedComponentsWithStats(colour, labels, stats, centroids, 8, CV_32S);
  const cv::Rect touched = quarter.to_shrunk(box);
  std::vector<bool> touches(static_cast<std::size_t>(m), false);
  for (int r = touched.y; r < touched.br().y; ++r) {
    for (int col = touched.x; col < touched.br().x; ++col) touches[static_cast<std::size_t>(labels.at<int>(r, col))] = true;
  }
  const auto grow = [&](int i) { box |= quarter.to_image(component_box(stats, i)) & cv::Rect({0, 0}, chroma.size()); };
  const auto on_body = [&](int i) {
    return markers_apart && on_dark_body(labels, i, component_box(stats, i), planes.shrunk(Channel::kGrey, quarter.factor));
  };
  cv::Mat of_region;
  const auto orange = [&](int i) {
    if (!orange_apart || high_is_colour) return false;
    const cv::Rect b = component_box(stats, i);
    cv::compare(labels(b), i, of_region, cv::CMP_EQ);
    return cv::mean(planes.shrunk(Channel::kCr, quarter.factor)(b), of_region)[0] > kMaxYellowCr;
  };
  // Orange regions the box touches are not of the goal: the box is made
  // again from the others alone (the window's own part of it included
  // orange).
  for (int i = 1; i < m; ++i) {
    if (!touches[static_cast<std::size_t>(i)] || !orange(i)) continue;
    touches[static_cast<std::size_t>(i)] = false;
    box = cv::Rect();
  }
  int touched_area = 0;
  bool all_on_body = true;
  for (int i = 1; i < m; ++i) {
    if (!touches[static_cast<std::size_t>(i)]) continue;
    grow(i);
    touched_area = std::max(touched_area, stats.at<int>(i, cv::CC_STAT_AREA));
    all_on_body = all_on_body && on_body(i);
  }
  // Only orange, or only robots' markers (of the goals' colours, on their
  // dark bodies): no goal.
  if (box.empty() || (touched_area > 0 && all_on_body)) return std::nullopt;
  // A robot or an obstacle in front splits a goal into parts side by side:
  // the regions of its colour at least a quarter the size of the part found,
  // or at least half as tall as it, whose rows overlap its rows by a third
  // of the lower of the two are the rest of it (a robot's marker, a thin
  // ellipse, is smaller and flat; the goal's nearer side reaches lower than
  // the part behind; a goal's post showing between robots in front is
  // narrow, a fifth of the part found, but taller: session 8, the last goal
  // of the first held-out set found in part, 94.7 -> 100 % at 970 lux).
  const cv::Rect rows = box;
  for (int i = 1; i < m; ++i) {
    if (touches[static_cast<std::size_t>(i)]) continue;
    const cv::Rect region = quarter.to_image(component_box(stats, i));
    if (stats.at<int>(i, cv::CC_STAT_AREA) * 4 < touched_area && region.height * 2 < rows.height) continue;
    const int top = std::max(region.y, rows.y), bottom = std::min(region.br().y, rows.br().y);
    if ((bottom - top) * 3 < std::min(region.height, rows.height)) continue;
    const auto marker_on = [&region](const cv::Rect& robot) { return (robot & region).area() >= kOnRobot * region.area(); };
    const bool flat = region.width >= kFlatPart * region.height;
    if (on_body(i) || orange(i) || (flat && std::any_of(robots.begin(), robots.end(), marker_on))) continue;
    grow(i);
  }
  return box;
}

}  // namespace percept::vision
