#pragma once
// Svr: one epsilon-SVR with an RBF kernel (OpenCV's cv::ml::SVM) on
// standardised features and a standardised target, so that one grid of C
// and gamma fits any feature's units; and its k-fold cross-validation over
// such a grid (the chosen parameters and every cell's error are kept).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core/persistence.hpp>
#include <opencv2/ml.hpp>

namespace percept::calibration {

struct SvrParams {
  double c = 10;
  double gamma = 0.3;    // on standardised features
  double epsilon = 0.02; // in target standard deviations
};

// Samples: one row of features per sample, and its target.
struct Samples {
  std::vector<std::vector<double>> x;
  std::vector<double> y;
  std::size_t size() const { return y.size(); }
};

class Svr {
 public:
  // Throws std::invalid_argument for fewer than 2 samples or ragged rows.
  static Svr train(const Samples& samples, const SvrParams& params);
  double predict(const std::vector<double>& features) const;
  std::size_t features() const { return mean_.size(); }
  const SvrParams& params() const { return params_; }

  // Written as a map under `name`; read() throws std::runtime_error naming
  // what is missing or wrong.
  void write(cv::FileStorage& fs, const std::string& name) const;
  static Svr read(const cv::FileNode& node, const std::string& what);

 private:
  std::vector<double> mean_, scale_;  // per feature
  double y_mean_ = 0, y_scale_ = 1;
  SvrParams params_;
  cv::Ptr<cv::ml::SVM> svm_;  // none: the target was a constant, its mean
};

struct SvrGrid {
  std::vector<double> c{1, 10, 100, 1000};
  std::vector<double> gamma{0.03, 0.1, 0.3, 1, 3};
  double epsilon = 0.02;
  int folds = 5;
};

struct GridCell {
  SvrParams params;
  double mean_abs_error = 0;  // out of fold, in target units
};

struct CrossValidation {
  GridCell best;
  std::vector<GridCell> cells;
  std::vector<double> out_of_fold;  // the best cell's prediction of each sample
};

// k-fold cross-validation of every (C, gamma) of the grid; the folds are a
// shuffle drawn from `seed`. `progress` is told each finished cell.
CrossValidation cross_validate(const Samples& samples, const SvrGrid& grid, std::uint64_t seed,
                               const std::function<void(std::size_t done, std::size_t total)>& progress = {});

// OpenCV's own trainAuto over its default C and gamma grids (raw features,
// as a user of it would call it; epsilon 0.1), cross-validated on the same
// folds: the comparison the grid above is chosen against.
double trainauto_mean_abs_error(const Samples& samples, int folds, std::uint64_t seed);

}  // namespace percept::calibration
