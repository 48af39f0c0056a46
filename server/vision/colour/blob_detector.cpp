#include "vision/colour/blob_detector.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace percept::vision {

std::vector<Detection> detect_blobs(const ColourClassifier& cc, const cv::Mat& bgr, const BlobOptions& o) {
  cv::Mat small;
  cv::resize(bgr, small, {bgr.cols / o.stride, bgr.rows / o.stride}, 0, 0, cv::INTER_NEAREST);
  const cv::Mat classes = cc.classify(small);
  std::vector<Detection> out;
  for (const ColourClass c : {ColourClass::kBall, ColourClass::kYellow, ColourClass::kBlue}) {
    cv::Mat mask = classes == static_cast<int>(c), labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    for (int i = 1; i < n; ++i) {
      if (stats.at<int>(i, cv::CC_STAT_AREA) < o.min_pixels) continue;
      Detection d;
      d.box = cv::Rect(stats.at<int>(i, cv::CC_STAT_LEFT) * o.stride, stats.at<int>(i, cv::CC_STAT_TOP) * o.stride,
                       stats.at<int>(i, cv::CC_STAT_WIDTH) * o.stride, stats.at<int>(i, cv::CC_STAT_HEIGHT) * o.stride);
      d.centroid = {(centroids.at<double>(i, 0) + 0.5) * o.stride, (centroids.at<double>(i, 1) + 0.5) * o.stride};
      d.confidence = 1.0;
      if (c == ColourClass::kBall) {
        d.cls = "ball";
      } else {
        d.team = colour_class_name(c);
        const bool goal = d.box.width >= o.goal_min_width && d.box.width >= o.goal_aspect * d.box.height;
        d.cls = goal ? "goal" : "robot";
      }
      out.push_back(d);
    }
  }
  return out;
}

void sample_pixels(const cv::Mat& bgr, const std::vector<VocObject>& objects, int per_object, int background,
                   cv::RNG& rng, cv::Mat& samples, cv::Mat& labels) {
  cv::Mat ycc;
  cv::cvtColor(bgr, ycc, cv::COLOR_BGR2YCrCb);
  const auto push = [&](const cv::Vec3b& p, ColourClass c) {
    const float row[3] = {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f};
    samples.push_back(cv::Mat(1, 3, CV_32F, const_cast<float*>(row)));
    labels.push_back(static_cast<int>(c));
  };
  cv::Mat inside = cv::Mat::zeros(bgr.size(), CV_8U);
  for (const auto& o : objects) {
    inside(o.box & cv::Rect({0, 0}, bgr.size())).setTo(1);
    ColourClass c;
    if (o.name == "ball") {
      c = ColourClass::kBall;
    } else if (o.team == "yellow") {
      c = ColourClass::kYellow;
    } else if (o.team == "blue") {
      c = ColourClass::kBlue;
    } else {
      continue;
    }
    if (o.difficult) continue;
    // The box's most saturated pixels are the object's colour (a robot's
    // box is mostly its dark body; its marker is the saturated part).
    const cv::Rect box = o.box & cv::Rect({0, 0}, bgr.size());
    std::vector<std::pair<double, cv::Point>> sat;
    for (int y = box.y; y < box.br().y; ++y) {
      for (int x = box.x; x < box.br().x; ++x) {
        const auto& p = ycc.at<cv::Vec3b>(y, x);
        sat.emplace_back(std::hypot(p[1] - 128.0, p[2] - 128.0), cv::Point(x, y));
      }
    }
    if (sat.empty()) continue;
    std::sort(sat.begin(), sat.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    const std::size_t top = std::max<std::size_t>(1, sat.size() / (c == ColourClass::kBall ? 2 : 10));
    for (int k = 0; k < per_object; ++k) push(ycc.at<cv::Vec3b>(sat[static_cast<std::size_t>(rng.uniform(0, static_cast<int>(top)))].second), c);
  }
  for (int k = 0, tries = 0; k < background && tries < 50 * background; ++tries) {
    const cv::Point p(rng.uniform(0, bgr.cols), rng.uniform(0, bgr.rows));
    if (inside.at<std::uint8_t>(p)) continue;
    push(ycc.at<cv::Vec3b>(p), ColourClass::kBackground);
    ++k;
  }
}

}  // namespace percept::vision
