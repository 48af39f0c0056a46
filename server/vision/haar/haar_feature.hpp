#pragma once
// Haar-like features (seed 000, Fig. 5): edge features (two bands,
// horizontal or vertical), line features (three or four bands) and the
// centre-surround feature, upright, at every position and scale in the
// training window. Each is a weighted sum of up to three rectangles in the
// form OpenCV's cascade files use: the whole template with weight -1 plus
// the stand-out part with a positive weight, so a feature reads the same in
// our evaluator and in cv::CascadeClassifier.
//
// Tilted (45 degree) features are left out: Fig. 5 shows upright templates
// only, and the ball is round.

#include <array>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/haar/integral_image.hpp"

namespace percept::vision {

enum class HaarKind { kEdgeX2, kEdgeY2, kLineX3, kLineY3, kLineX4, kLineY4, kCentreSurround };

std::string haar_kind_name(HaarKind kind);  // OpenCV's names: haar_x2, haar_y2, ..., haar_point

struct WeightedRect {
  cv::Rect rect;   // in window coordinates
  float weight;
};

struct HaarFeature {
  HaarKind kind;
  std::array<WeightedRect, 3> rects{};
  int count = 0;

  // Raw value at a window whose top-left corner is `origin`.
  double value(const IntegralImage& ii, cv::Point origin) const {
    double v = 0;
    for (int i = 0; i < count; ++i) {
      const auto& wr = rects[static_cast<std::size_t>(i)];
      v += wr.weight * static_cast<double>(ii.sum(wr.rect + origin));
    }
    return v;
  }
};

// The template of `kind` with unit cell (dx, dy) at (x, y).
HaarFeature make_haar(HaarKind kind, int x, int y, int dx, int dy);
// Its size in cells (width, height): x2 is 2 x 1, point is 3 x 3, ...
cv::Size haar_cells(HaarKind kind);

// Every feature of the given kinds that fits in a window of `size`.
std::vector<HaarFeature> enumerate_haar(cv::Size window, const std::vector<HaarKind>& kinds);
const std::vector<HaarKind>& all_haar_kinds();

}  // namespace percept::vision
