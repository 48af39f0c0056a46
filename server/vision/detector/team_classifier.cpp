#include "vision/detector/team_classifier.hpp"

#include <algorithm>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace percept::vision {

cv::Mat TeamClassifier::features(const cv::Mat& bgr) {
  cv::Mat w, ycc;
  cv::resize(bgr.rowRange(0, std::max(1, bgr.rows / 2)), w, {16, 8}, 0, 0, cv::INTER_AREA);
  cv::cvtColor(w, ycc, cv::COLOR_BGR2YCrCb);
  cv::Mat out = cv::Mat::zeros(1, 64, CV_32F);
  for (int r = 0; r < ycc.rows; ++r) {
    for (int c = 0; c < ycc.cols; ++c) {
      const auto& p = ycc.at<cv::Vec3b>(r, c);
      out.at<float>(0, (p[1] >> 5) * 8 + (p[2] >> 5)) += 1.0f / static_cast<float>(w.total());
    }
  }
  return out;
}

void TeamClassifier::train(const std::vector<cv::Mat>& windows, const std::vector<std::string>& teams) {
  names_.clear();
  for (const auto& t : teams) {
    if (std::find(names_.begin(), names_.end(), t) == names_.end()) names_.push_back(t);
  }
  std::sort(names_.begin(), names_.end());
  if (names_.size() < 2) throw std::invalid_argument("a team classifier needs robots of two teams or more");
  cv::Mat x, y;
  for (std::size_t i = 0; i < windows.size(); ++i) {
    x.push_back(features(windows[i]));
    y.push_back(static_cast<int>(std::find(names_.begin(), names_.end(), teams[i]) - names_.begin()));
  }
  svm_ = cv::ml::SVM::create();
  svm_->setType(cv::ml::SVM::C_SVC);
  svm_->setKernel(cv::ml::SVM::RBF);
  svm_->trainAuto(cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, y), 5);
}

std::string TeamClassifier::classify(const cv::Mat& bgr) const {
  if (!trained()) throw std::logic_error("TeamClassifier used before training or loading");
  const int k = static_cast<int>(svm_->predict(features(bgr)));
  return k >= 0 && k < static_cast<int>(names_.size()) ? names_[static_cast<std::size_t>(k)] : std::string();
}

void TeamClassifier::save(const std::string& path) const {
  if (!trained()) throw std::logic_error("TeamClassifier::save before training");
  cv::FileStorage fs(path, cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw std::runtime_error(path + ": cannot write the team classifier");
  svm_->write(fs);
  fs << "percept_teams" << names_;
}

void TeamClassifier::load(const std::string& path) {
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": not a readable team classifier (" + e.msg + ")");
  }
  if (!fs.isOpened()) throw std::runtime_error(path + ": cannot open the team classifier");
  auto svm = cv::ml::SVM::create();
  std::vector<std::string> names;
  try {
    svm->read(fs.root());
    fs["percept_teams"] >> names;
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": not a team classifier (" + e.msg + ")");
  }
  if (!svm->isTrained() || svm->getVarCount() != 64 || names.size() < 2) {
    throw std::runtime_error(path + ": not a team classifier for these features (or fewer than two teams)");
  }
  svm_ = svm;
  names_ = names;
}

}  // namespace percept::vision
