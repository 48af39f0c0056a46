#pragma once
// One boosted stage: Gentle AdaBoost (Friedman, Hastie & Tibshirani) with
// regression stumps over precomputed feature values, as opencv_traincascade
// did by default (GAB). Gentle rather than Discrete AdaBoost: its bounded,
// real-valued leaf updates are less hurt by the outliers of hard-negative
// mining (mislabelled or ambiguous windows), and it is what the OpenCV file
// format was designed around.
//
// Stumps are added until the stage, with its threshold set to keep
// `min_hit_rate` of the positives, passes at most `max_false_alarm` of the
// negatives, or `max_weak` stumps are in.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/haar/cascade.hpp"

namespace percept::vision {

struct StageOptions {
  double min_hit_rate = 0.995;
  double max_false_alarm = 0.5;
  int max_weak = 60;
  int threads = 2;
};

struct StageStats {
  int stumps = 0;
  double hit_rate = 0;     // on the stage's positives
  double false_alarm = 0;  // on the stage's negatives
};

// `values` is samples x features (CV_32F), the normalised feature values;
// `labels` +1 (object) or -1, one per row. `feature_ids` maps a column to its
// index in the cascade's feature list.
Stage train_stage(const cv::Mat& values, const std::vector<int>& labels, const std::vector<int>& feature_ids,
                  const StageOptions& options, StageStats* stats = nullptr);

}  // namespace percept::vision
