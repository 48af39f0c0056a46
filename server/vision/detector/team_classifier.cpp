#include "vision/detector/team_classifier.hpp"

#include <algorithm>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "vision/haar/model_file.hpp"

namespace percept::vision {

cv::Mat TeamClassifier::features(const cv::Mat& bgr) {
  // The marker is on top of the robot, in the middle: the upper part of the
  // window's middle (not its sides, where a goal or another robot may
  // stand), and there its most colourful pixels (the body is dark, the
  // carpet a paler green): a Cr/Cb histogram of the most saturated fifth of
  // them, and their mean Cr and Cb.
  const cv::Rect top(bgr.cols / 5, bgr.rows / 20, std::max(1, bgr.cols * 3 / 5), std::max(1, bgr.rows * 2 / 5));
  cv::Mat w, ycc;
  cv::resize(bgr(top & cv::Rect({0, 0}, bgr.size())), w, {24, 16}, 0, 0, cv::INTER_AREA);
  cv::cvtColor(w, ycc, cv::COLOR_BGR2YCrCb);
  std::vector<std::pair<int, cv::Vec3b>> px;
  for (int r = 0; r < ycc.rows; ++r) {
    for (int c = 0; c < ycc.cols; ++c) {
      const auto& p = ycc.at<cv::Vec3b>(r, c);
      px.emplace_back((p[1] - 128) * (p[1] - 128) + (p[2] - 128) * (p[2] - 128), p);
    }
  }
  const std::size_t n = px.size() / 5;
  std::partial_sort(px.begin(), px.begin() + static_cast<long>(n), px.end(),
                    [](const auto& a, const auto& b) { return a.first > b.first; });
  cv::Mat out = cv::Mat::zeros(1, kFeatures, CV_32F);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = px[i].second;
    out.at<float>(0, (p[1] >> 5) * 8 + (p[2] >> 5)) += 1.0f / static_cast<float>(n);
    out.at<float>(0, 64) += static_cast<float>(p[1]) / (255.0f * static_cast<float>(n));
    out.at<float>(0, 65) += static_cast<float>(p[2]) / (255.0f * static_cast<float>(n));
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
  const cv::FileStorage fs = open_model_file(path, "team classifier");
  auto svm = cv::ml::SVM::create();
  std::vector<std::string> names;
  try {
    svm->read(fs.root());
    fs["percept_teams"] >> names;
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": not a team classifier (" + e.msg + ")");
  }
  if (!svm->isTrained() || svm->getVarCount() != kFeatures || names.size() < 2) {
    throw std::runtime_error(path + ": not a team classifier for these features (or fewer than two teams)");
  }
  svm_ = svm;
  names_ = names;
}

}  // namespace percept::vision
