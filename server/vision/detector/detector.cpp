#include "vision/detector/detector.hpp"

#include <filesystem>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "vision/haar/cascade_xml.hpp"

namespace percept::vision {

namespace fs = std::filesystem;

Detector Detector::load(const std::string& dir, const std::vector<std::string>& classes) {
  Detector d;
  for (const auto& cls : classes) {
    ClassModel m;
    m.name = cls;
    m.cascade = read_cascade_xml((fs::path(dir) / cls / "cascade.xml").string());
    m.svm.load((fs::path(dir) / cls / "svm.yml").string());
    d.add(std::move(m));
  }
  return d;
}

std::vector<Detection> Detector::detect(const cv::Mat& bgr, const ScanOptions& so, DetectStats* stats) const {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  std::vector<Detection> out;
  for (const auto& m : models_) {
    ScanOptions raw = so;
    raw.min_neighbors = 0;  // the SVM looks at every accepted window; merging comes after
    ScanStats ss;
    const auto windows = scan(m.cascade, grey, raw, &ss);
    std::vector<cv::Rect> kept;
    std::vector<double> scores;
    for (const auto& w : windows) {
      const double dval = m.svm.decision(bgr(w));
      if (dval > 0) {
        kept.push_back(w);
        scores.push_back(dval);
      }
    }
    if (stats) {
      stats->windows += ss.windows;
      stats->cascade_accepted += static_cast<long>(windows.size());
      stats->svm_rejected += static_cast<long>(windows.size() - kept.size());
    }
    // Merge overlapping windows; a merged detection's confidence is its best window's.
    std::vector<int> labels;
    const int groups = cv::partition(kept, labels, [](const cv::Rect& a, const cv::Rect& b) {
      return (a & b).area() > 0.3 * std::min(a.area(), b.area());
    });
    std::vector<cv::Rect2d> sum(static_cast<std::size_t>(groups));
    std::vector<int> count(static_cast<std::size_t>(groups), 0);
    std::vector<double> best(static_cast<std::size_t>(groups), -1e9);
    for (std::size_t i = 0; i < kept.size(); ++i) {
      const auto g = static_cast<std::size_t>(labels[i]);
      sum[g].x += kept[i].x;
      sum[g].y += kept[i].y;
      sum[g].width += kept[i].width;
      sum[g].height += kept[i].height;
      ++count[g];
      best[g] = std::max(best[g], scores[i]);
    }
    for (std::size_t g = 0; g < sum.size(); ++g) {
      if (count[g] < std::max(1, so.min_neighbors)) continue;
      const double n = count[g];
      Detection d;
      d.cls = m.name;
      d.box = cv::Rect(static_cast<int>(sum[g].x / n), static_cast<int>(sum[g].y / n), static_cast<int>(sum[g].width / n),
                       static_cast<int>(sum[g].height / n));
      d.centroid = {d.box.x + d.box.width / 2.0, d.box.y + d.box.height / 2.0};
      d.confidence = SvmStage::confidence(best[g]);
      out.push_back(d);
    }
  }
  return out;
}

}  // namespace percept::vision
