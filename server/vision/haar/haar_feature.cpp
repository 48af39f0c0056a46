#include "vision/haar/haar_feature.hpp"

namespace percept::vision {

std::string haar_kind_name(HaarKind k) {
  switch (k) {
    case HaarKind::kEdgeX2: return "haar_x2";
    case HaarKind::kEdgeY2: return "haar_y2";
    case HaarKind::kLineX3: return "haar_x3";
    case HaarKind::kLineY3: return "haar_y3";
    case HaarKind::kLineX4: return "haar_x4";
    case HaarKind::kLineY4: return "haar_y4";
    case HaarKind::kCentreSurround: return "haar_point";
  }
  return "?";
}

cv::Size haar_cells(HaarKind k) {
  switch (k) {
    case HaarKind::kEdgeX2: return {2, 1};
    case HaarKind::kEdgeY2: return {1, 2};
    case HaarKind::kLineX3: return {3, 1};
    case HaarKind::kLineY3: return {1, 3};
    case HaarKind::kLineX4: return {4, 1};
    case HaarKind::kLineY4: return {1, 4};
    case HaarKind::kCentreSurround: return {3, 3};
  }
  return {1, 1};
}

HaarFeature make_haar(HaarKind k, int x, int y, int dx, int dy) {
  HaarFeature f;
  f.kind = k;
  const cv::Size c = haar_cells(k);
  f.rects[0] = {cv::Rect(x, y, c.width * dx, c.height * dy), -1.0f};
  switch (k) {
    case HaarKind::kEdgeX2: f.rects[1] = {cv::Rect(x + dx, y, dx, dy), 2.0f}; break;
    case HaarKind::kEdgeY2: f.rects[1] = {cv::Rect(x, y + dy, dx, dy), 2.0f}; break;
    case HaarKind::kLineX3: f.rects[1] = {cv::Rect(x + dx, y, dx, dy), 3.0f}; break;
    case HaarKind::kLineY3: f.rects[1] = {cv::Rect(x, y + dy, dx, dy), 3.0f}; break;
    case HaarKind::kLineX4: f.rects[1] = {cv::Rect(x + dx, y, 2 * dx, dy), 2.0f}; break;
    case HaarKind::kLineY4: f.rects[1] = {cv::Rect(x, y + dy, dx, 2 * dy), 2.0f}; break;
    case HaarKind::kCentreSurround: f.rects[1] = {cv::Rect(x + dx, y + dy, dx, dy), 9.0f}; break;
  }
  f.count = 2;
  return f;
}

std::vector<HaarFeature> enumerate_haar(cv::Size window, const std::vector<HaarKind>& kinds) {
  std::vector<HaarFeature> out;
  for (HaarKind k : kinds) {
    const cv::Size c = haar_cells(k);
    for (int dx = 1; dx * c.width <= window.width; ++dx) {
      for (int dy = 1; dy * c.height <= window.height; ++dy) {
        for (int x = 0; x + dx * c.width <= window.width; ++x) {
          for (int y = 0; y + dy * c.height <= window.height; ++y) out.push_back(make_haar(k, x, y, dx, dy));
        }
      }
    }
  }
  return out;
}

const std::vector<HaarKind>& all_haar_kinds() {
  static const std::vector<HaarKind> kinds{HaarKind::kEdgeX2, HaarKind::kEdgeY2, HaarKind::kLineX3,
                                           HaarKind::kLineY3, HaarKind::kLineX4, HaarKind::kLineY4,
                                           HaarKind::kCentreSurround};
  return kinds;
}

}  // namespace percept::vision
