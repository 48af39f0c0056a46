#pragma once
// TeamClassifier: tells robots apart by the colour of their top marker (the
// paper's robots carry a team colour on top). An RBF SVM on the colour of
// the most saturated pixels of the window's upper middle (features()).

#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

namespace percept::vision {

class TeamClassifier {
 public:
  // `windows[i]` is a colour window of a robot of team `teams[i]`.
  void train(const std::vector<cv::Mat>& windows, const std::vector<std::string>& teams);
  std::string classify(const cv::Mat& bgr_window) const;
  const std::vector<std::string>& teams() const { return names_; }
  bool trained() const { return svm_ && svm_->isTrained(); }

  void save(const std::string& path) const;
  // Throws std::runtime_error naming the file when it is missing or wrong.
  void load(const std::string& path);

  static constexpr int kFeatures = 66;
  static cv::Mat features(const cv::Mat& bgr_window);  // 1 x kFeatures, CV_32F

 private:
  cv::Ptr<cv::ml::SVM> svm_;
  std::vector<std::string> names_;
};

}  // namespace percept::vision
