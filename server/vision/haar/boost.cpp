#include "vision/haar/boost.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <opencv2/core/utility.hpp>

namespace percept::vision {
namespace {

struct Split {
  double gain = -1;
  float threshold = 0;
  float left = 0, right = 0;
};

// The best regression stump on one column, given the samples sorted by it.
Split best_split(const float* column, std::size_t stride, const std::vector<int>& order, const std::vector<double>& w,
                 const std::vector<int>& y, double w_total, double s_total) {
  Split best;
  double wl = 0, sl = 0;
  for (std::size_t k = 0; k + 1 < order.size(); ++k) {
    const int i = order[k];
    wl += w[static_cast<std::size_t>(i)];
    sl += w[static_cast<std::size_t>(i)] * y[static_cast<std::size_t>(i)];
    const float a = column[static_cast<std::size_t>(i) * stride];
    const float b = column[static_cast<std::size_t>(order[k + 1]) * stride];
    if (a == b) continue;  // no threshold between equal values
    const double wr = w_total - wl, sr = s_total - sl;
    if (wl <= 0 || wr <= 0) continue;
    const double gain = sl * sl / wl + sr * sr / wr;
    if (gain > best.gain) {
      best.gain = gain;
      best.threshold = a + (b - a) / 2;  // halfway: no sample sits on it
      best.left = static_cast<float>(sl / wl);
      best.right = static_cast<float>(sr / wr);
    }
  }
  return best;
}

}  // namespace

Stage train_stage(const cv::Mat& values, const std::vector<int>& labels, const std::vector<int>& feature_ids,
                  const StageOptions& opt, StageStats* stats) {
  const int n = values.rows, f = values.cols;
  if (n != static_cast<int>(labels.size()) || f != static_cast<int>(feature_ids.size()) || values.type() != CV_32F) {
    throw std::invalid_argument("train_stage: values, labels and feature ids disagree");
  }
  const auto npos = static_cast<std::size_t>(std::count(labels.begin(), labels.end(), 1));
  const std::size_t nneg = labels.size() - npos;
  if (npos == 0 || nneg == 0) throw std::invalid_argument("train_stage needs positives and negatives");

  // Each column's sample order, once.
  std::vector<std::vector<int>> order(static_cast<std::size_t>(f));
  cv::parallel_for_(cv::Range(0, f), [&](const cv::Range& r) {
    for (int j = r.start; j < r.end; ++j) {
      auto& o = order[static_cast<std::size_t>(j)];
      o.resize(static_cast<std::size_t>(n));
      std::iota(o.begin(), o.end(), 0);
      std::sort(o.begin(), o.end(), [&](int a, int b) { return values.at<float>(a, j) < values.at<float>(b, j); });
    }
  }, opt.threads);

  std::vector<double> w(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) w[static_cast<std::size_t>(i)] = labels[static_cast<std::size_t>(i)] > 0 ? 0.5 / static_cast<double>(npos) : 0.5 / static_cast<double>(nneg);
  std::vector<double> sum(static_cast<std::size_t>(n), 0.0);
  Stage stage;
  StageStats st;
  const float* base = values.ptr<float>(0);
  const std::size_t stride = values.step1();
  for (int round = 0; round < opt.max_weak; ++round) {
    double w_total = 0, s_total = 0;
    for (int i = 0; i < n; ++i) {
      w_total += w[static_cast<std::size_t>(i)];
      s_total += w[static_cast<std::size_t>(i)] * labels[static_cast<std::size_t>(i)];
    }
    // The best stump over all columns (each thread its own best, then merged).
    std::vector<std::pair<Split, int>> best_of(static_cast<std::size_t>(std::max(1, opt.threads)) * 4, {Split{}, -1});
    const int chunks = static_cast<int>(best_of.size());
    cv::parallel_for_(cv::Range(0, chunks), [&](const cv::Range& r) {
      for (int c = r.start; c < r.end; ++c) {
        auto& b = best_of[static_cast<std::size_t>(c)];
        for (int j = c; j < f; j += chunks) {
          const Split s = best_split(base + j, stride, order[static_cast<std::size_t>(j)], w, labels, w_total, s_total);
          if (s.gain > b.first.gain) b = {s, j};
        }
      }
    }, opt.threads);
    auto best = best_of.front();
    for (const auto& b : best_of) {
      if (b.first.gain > best.first.gain || (b.first.gain == best.first.gain && b.second < best.second)) best = b;
    }
    if (best.second < 0) break;  // nothing splits
    const Split& s = best.first;
    stage.stumps.push_back({feature_ids[static_cast<std::size_t>(best.second)], s.threshold, s.left, s.right});
    double norm = 0;
    for (int i = 0; i < n; ++i) {
      const float v = values.at<float>(i, best.second);
      const double h = v < s.threshold ? s.left : s.right;
      sum[static_cast<std::size_t>(i)] += h;
      w[static_cast<std::size_t>(i)] *= std::exp(-labels[static_cast<std::size_t>(i)] * h);
      norm += w[static_cast<std::size_t>(i)];
    }
    for (auto& x : w) x /= norm;

    // The stage threshold that keeps min_hit_rate of the positives.
    std::vector<double> pos;
    for (int i = 0; i < n; ++i) {
      if (labels[static_cast<std::size_t>(i)] > 0) pos.push_back(sum[static_cast<std::size_t>(i)]);
    }
    std::sort(pos.begin(), pos.end());
    const auto drop = static_cast<std::size_t>(std::floor((1.0 - opt.min_hit_rate) * static_cast<double>(pos.size())));
    const double thr = pos[std::min(drop, pos.size() - 1)] - 1e-6;  // below it, for float rounding
    stage.threshold = static_cast<float>(thr);
    std::size_t hits = 0, fas = 0;
    for (int i = 0; i < n; ++i) {
      const bool pass = sum[static_cast<std::size_t>(i)] >= stage.threshold;
      (labels[static_cast<std::size_t>(i)] > 0 ? hits : fas) += pass;
    }
    st.stumps = static_cast<int>(stage.stumps.size());
    st.hit_rate = static_cast<double>(hits) / static_cast<double>(npos);
    st.false_alarm = static_cast<double>(fas) / static_cast<double>(nneg);
    if (st.false_alarm <= opt.max_false_alarm) break;
  }
  if (stats) *stats = st;
  return stage;
}

}  // namespace percept::vision
