#pragma once
// Detector: for each object class, its boosted cascade proposes windows over
// an image pyramid and its SVM stage keeps the real ones (seed 000, Fig. 7);
// overlapping detections are merged; each carries a confidence in 0..1.
// A model folder holds one sub-folder per class with cascade.xml and
// svm.yml, as percept-train writes them.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/haar/cascade.hpp"
#include "vision/haar/detector.hpp"
#include "vision/haar/svm_stage.hpp"

namespace percept::vision {

struct ClassModel {
  std::string name;
  Cascade cascade;
  SvmStage svm;
};

struct Detection {
  std::string cls;
  cv::Rect box;
  cv::Point2d centroid;
  double confidence = 0;
};

struct DetectStats {
  long windows = 0;
  long cascade_accepted = 0;
  long svm_rejected = 0;
};

class Detector {
 public:
  // Loads <dir>/<class>/cascade.xml and svm.yml for each class; throws
  // std::runtime_error naming the missing, truncated or wrong file.
  static Detector load(const std::string& dir, const std::vector<std::string>& classes);
  void add(ClassModel model) { models_.push_back(std::move(model)); }

  std::vector<Detection> detect(const cv::Mat& bgr, const ScanOptions& scan_options, DetectStats* stats = nullptr) const;
  const std::vector<ClassModel>& models() const { return models_; }

 private:
  std::vector<ClassModel> models_;
};

}  // namespace percept::vision
