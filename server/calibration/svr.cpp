#include "calibration/svr.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include "vision/haar/svm_nodes.hpp"

namespace percept::calibration {

namespace {

// Mean and standard deviation (1 when it is 0: a constant feature).
std::pair<double, double> moments(const std::vector<double>& v) {
  const double n = static_cast<double>(v.size());
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  double ss = 0;
  for (double a : v) ss += (a - mean) * (a - mean);
  const double sd = std::sqrt(ss / n);
  return {mean, sd > 1e-12 ? sd : 1.0};
}

void check(const Samples& s) {
  if (s.size() < 2 || s.x.size() != s.y.size()) throw std::invalid_argument("svr: needs at least 2 samples, one target each");
  for (const auto& row : s.x) {
    if (row.size() != s.x.front().size() || row.empty()) throw std::invalid_argument("svr: ragged or empty feature rows");
  }
}

cv::Ptr<cv::ml::SVM> make_svm() {
  auto svm = cv::ml::SVM::create();
  svm->setType(cv::ml::SVM::EPS_SVR);
  svm->setKernel(cv::ml::SVM::RBF);
  svm->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 100000, 1e-4));
  return svm;
}

Samples subset(const Samples& s, const std::vector<std::size_t>& rows) {
  Samples out;
  for (std::size_t r : rows) {
    out.x.push_back(s.x[r]);
    out.y.push_back(s.y[r]);
  }
  return out;
}

// Each sample's fold, from a shuffle drawn from `seed`.
std::vector<int> fold_of(std::size_t n, int folds, std::uint64_t seed) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<int> fold(n);
  for (std::size_t i = 0; i < n; ++i) fold[order[i]] = static_cast<int>(i % static_cast<std::size_t>(folds));
  return fold;
}

// Out-of-fold predictions of `fit` (trained on the other folds) for every sample.
template <typename Fit>
std::vector<double> out_of_fold(const Samples& s, const std::vector<int>& fold, int folds, Fit fit) {
  std::vector<double> pred(s.size());
  for (int k = 0; k < folds; ++k) {
    std::vector<std::size_t> train_rows, test_rows;
    for (std::size_t i = 0; i < s.size(); ++i) (fold[i] == k ? test_rows : train_rows).push_back(i);
    if (test_rows.empty() || train_rows.size() < 2) continue;
    const auto predict = fit(subset(s, train_rows));
    for (std::size_t i : test_rows) pred[i] = predict(s.x[i]);
  }
  return pred;
}

double mean_abs(const std::vector<double>& pred, const std::vector<double>& y) {
  double sum = 0;
  for (std::size_t i = 0; i < y.size(); ++i) sum += std::abs(pred[i] - y[i]);
  return sum / static_cast<double>(y.size());
}

cv::Mat to_mat(const std::vector<double>& row) {
  cv::Mat m(1, static_cast<int>(row.size()), CV_32F);
  for (std::size_t j = 0; j < row.size(); ++j) m.at<float>(0, static_cast<int>(j)) = static_cast<float>(row[j]);
  return m;
}

}  // namespace

Svr Svr::train(const Samples& s, const SvrParams& p) {
  check(s);
  Svr out;
  out.params_ = p;
  const std::size_t n = s.size(), f = s.x.front().size();
  for (std::size_t j = 0; j < f; ++j) {
    std::vector<double> col(n);
    for (std::size_t i = 0; i < n; ++i) col[i] = s.x[i][j];
    const auto [m, sd] = moments(col);
    out.mean_.push_back(m);
    out.scale_.push_back(sd);
  }
  std::tie(out.y_mean_, out.y_scale_) = moments(s.y);
  cv::Mat x(static_cast<int>(n), static_cast<int>(f), CV_32F), y(static_cast<int>(n), 1, CV_32F);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < f; ++j) {
      x.at<float>(static_cast<int>(i), static_cast<int>(j)) = static_cast<float>((s.x[i][j] - out.mean_[j]) / out.scale_[j]);
    }
    y.at<float>(static_cast<int>(i)) = static_cast<float>((s.y[i] - out.y_mean_) / out.y_scale_);
  }
  // A target that stays inside the epsilon tube is its mean (libsvm would
  // find no support vector and refuse).
  bool constant = true;
  for (int i = 0; i < y.rows && constant; ++i) constant = std::abs(y.at<float>(i)) <= p.epsilon;
  if (constant) return out;
  out.svm_ = make_svm();
  out.svm_->setC(p.c);
  out.svm_->setGamma(p.gamma);
  out.svm_->setP(p.epsilon);
  out.svm_->train(x, cv::ml::ROW_SAMPLE, y);
  return out;
}

double Svr::predict(const std::vector<double>& features) const {
  if (features.size() != mean_.size()) throw std::invalid_argument("svr: wrong number of features");
  std::vector<double> z(features.size());
  for (std::size_t j = 0; j < z.size(); ++j) z[j] = (features[j] - mean_[j]) / scale_[j];
  if (!svm_) return y_mean_;
  return static_cast<double>(svm_->predict(to_mat(z))) * y_scale_ + y_mean_;
}

void Svr::write(cv::FileStorage& fs, const std::string& name) const {
  fs << name << "{";
  fs << "feature_mean" << mean_ << "feature_scale" << scale_ << "target_mean" << y_mean_ << "target_scale" << y_scale_;
  fs << "epsilon" << params_.epsilon;
  if (svm_) {
    fs << "svm" << "{";
    svm_->write(fs);
    fs << "}";
  }
  fs << "}";
}

Svr Svr::read(const cv::FileNode& node, const std::string& what) {
  if (node.empty() || !node.isMap()) throw std::runtime_error(what + ": no such model");
  Svr out;
  node["feature_mean"] >> out.mean_;
  node["feature_scale"] >> out.scale_;
  node["target_mean"] >> out.y_mean_;
  node["target_scale"] >> out.y_scale_;
  const auto finite = [](double v) { return std::isfinite(v); };
  if (out.mean_.empty() || out.mean_.size() != out.scale_.size() || out.mean_.size() > 64 || !(out.y_scale_ > 0) ||
      !finite(out.y_scale_) || !finite(out.y_mean_) || !std::all_of(out.mean_.begin(), out.mean_.end(), finite)) {
    throw std::runtime_error(what + ": feature or target scaling missing or wrong");
  }
  for (double sd : out.scale_) {
    if (!(sd > 0) || !finite(sd)) throw std::runtime_error(what + ": a feature scale is not positive");
  }
  node["epsilon"] >> out.params_.epsilon;
  if (node["svm"].empty()) return out;  // a constant: the target's mean
  // OpenCV's reader trusts the file's counts (it allocates what they say).
  vision::check_svm_nodes(node["svm"], static_cast<int>(out.mean_.size()), what, true);
  out.svm_ = make_svm();
  out.svm_->read(node["svm"]);
  if (!out.svm_->isTrained() || out.svm_->getVarCount() != static_cast<int>(out.mean_.size())) {
    throw std::runtime_error(what + ": the SVM has the wrong number of features");
  }
  out.params_ = {out.svm_->getC(), out.svm_->getGamma(), out.svm_->getP()};
  if (out.svm_->getType() != cv::ml::SVM::EPS_SVR || out.svm_->getKernelType() != cv::ml::SVM::RBF ||
      !(out.params_.gamma > 0) || !finite(out.params_.gamma)) {
    throw std::runtime_error(what + ": not an RBF epsilon-SVR");
  }
  return out;
}

CrossValidation cross_validate(const Samples& s, const SvrGrid& grid, std::uint64_t seed,
                               const std::function<void(std::size_t, std::size_t)>& progress) {
  check(s);
  if (grid.folds < 2) throw std::invalid_argument("svr: cross-validation needs at least 2 folds");
  const std::vector<int> fold = fold_of(s.size(), grid.folds, seed);
  CrossValidation cv;
  const std::size_t total = grid.c.size() * grid.gamma.size();
  for (double c : grid.c) {
    for (double gamma : grid.gamma) {
      const SvrParams p{c, gamma, grid.epsilon};
      auto pred = out_of_fold(s, fold, grid.folds, [&](const Samples& train) {
        return [svr = Svr::train(train, p)](const std::vector<double>& x) { return svr.predict(x); };
      });
      const GridCell cell{p, mean_abs(pred, s.y)};
      cv.cells.push_back(cell);
      if (cv.cells.size() == 1 || cell.mean_abs_error < cv.best.mean_abs_error) {
        cv.best = cell;
        cv.out_of_fold = std::move(pred);
      }
      if (progress) progress(cv.cells.size(), total);
    }
  }
  return cv;
}

double trainauto_mean_abs_error(const Samples& s, int folds, std::uint64_t seed) {
  check(s);
  const std::vector<int> fold = fold_of(s.size(), folds, seed);
  const auto pred = out_of_fold(s, fold, folds, [](const Samples& train) {
    cv::Mat x(static_cast<int>(train.size()), static_cast<int>(train.x.front().size()), CV_32F);
    cv::Mat y(static_cast<int>(train.size()), 1, CV_32F);
    for (std::size_t i = 0; i < train.size(); ++i) {
      to_mat(train.x[i]).copyTo(x.row(static_cast<int>(i)));
      y.at<float>(static_cast<int>(i)) = static_cast<float>(train.y[i]);
    }
    auto svm = make_svm();
    // Its default C and gamma grids; epsilon held at 0.1 target units (its
    // default p grid reaches 100, where no support vector is left and
    // OpenCV 4.6 asserts instead of skipping the cell).
    svm->setP(0.1);
    using G = cv::ml::SVM;
    svm->trainAuto(cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, y), 10, G::getDefaultGrid(G::C),
                   G::getDefaultGrid(G::GAMMA), cv::ml::ParamGrid(0.1, 0.1, 0));
    return [svm](const std::vector<double>& row) { return static_cast<double>(svm->predict(to_mat(row))); };
  });
  return mean_abs(pred, s.y);
}

}  // namespace percept::calibration
