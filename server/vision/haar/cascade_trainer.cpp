#include "vision/haar/cascade_trainer.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace percept::vision {
namespace {

struct Sample {
  IntegralImage ii;
  float norm;
};

}  // namespace

void compact_features(Cascade& c) {
  std::map<int, int> remap;
  std::vector<HaarFeature> kept;
  for (auto& st : c.stages) {
    for (auto& s : st.stumps) {
      auto [it, fresh] = remap.emplace(s.feature, static_cast<int>(kept.size()));
      if (fresh) kept.push_back(c.features[static_cast<std::size_t>(s.feature)]);
      s.feature = it->second;
    }
  }
  c.features = std::move(kept);
}

Cascade train_cascade(const std::vector<cv::Mat>& positives, const std::vector<Background>& backgrounds,
                      const CascadeTrainOptions& opt, std::vector<StageReport>* report,
                      const std::function<void(const StageReport&)>& progress) {
  if (positives.empty() || backgrounds.empty()) throw std::invalid_argument("train_cascade needs positives and backgrounds");
  std::mt19937_64 rng(opt.seed);
  Cascade c;
  c.window = opt.window;
  c.features = enumerate_haar(opt.window, all_haar_kinds());
  std::shuffle(c.features.begin(), c.features.end(), rng);
  if (static_cast<int>(c.features.size()) > opt.max_features) c.features.resize(static_cast<std::size_t>(opt.max_features));
  const int nf = static_cast<int>(c.features.size());

  std::vector<Sample> pos;
  for (const auto& p : positives) {
    if (p.size() != opt.window || p.type() != CV_8UC1) throw std::invalid_argument("positives must be grey crops of the window size");
    Sample s{IntegralImage(p), 0};
    s.norm = c.norm_factor(s.ii, {0, 0});
    if (s.norm > 0) pos.push_back(std::move(s));  // a flat crop can never be accepted
  }
  const int want_neg = opt.negatives_per_stage > 0 ? opt.negatives_per_stage : 2 * static_cast<int>(pos.size());
  std::vector<int> ids(static_cast<std::size_t>(nf));
  std::iota(ids.begin(), ids.end(), 0);

  for (int stage = 0; stage < opt.stages; ++stage) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto accepted = [&](const Sample& s) {
      const float norm = s.norm;
      for (const Stage& st : c.stages) {
        double sum = 0;
        for (const Stump& k : st.stumps) sum += c.feature_value(k.feature, s.ii, {0, 0}, norm) < k.threshold ? k.left : k.right;
        if (sum < st.threshold) return false;
      }
      return true;
    };
    std::vector<const Sample*> p_stage;
    for (const auto& s : pos) {
      if (accepted(s)) p_stage.push_back(&s);
    }
    // Hard negatives: random background windows the cascade still accepts.
    std::vector<Sample> negs;
    long draws = 0;
    std::uniform_int_distribution<std::size_t> pick(0, backgrounds.size() - 1);
    std::uniform_real_distribution<double> u(0, 1);
    cv::Mat crop;
    while (static_cast<int>(negs.size()) < want_neg && draws < opt.max_negative_draws) {
      ++draws;
      const Background& b = backgrounds[pick(rng)];
      const cv::Mat& bg = b.grey;
      const double max_scale = std::min(static_cast<double>(bg.cols) / opt.window.width, static_cast<double>(bg.rows) / opt.window.height);
      if (max_scale < 1) continue;
      const double scale = std::exp(u(rng) * std::log(std::min(max_scale, 12.0)));
      const cv::Size sz(static_cast<int>(opt.window.width * scale), static_cast<int>(opt.window.height * scale));
      const cv::Rect r(static_cast<int>(u(rng) * (bg.cols - sz.width)), static_cast<int>(u(rng) * (bg.rows - sz.height)), sz.width, sz.height);
      bool clear = true;  // no more than a fifth of the window on an object of the class
      for (const auto& a : b.avoid) clear = clear && (r & a).area() * 5 < r.area();
      if (!clear) continue;
      cv::resize(bg(r), crop, opt.window, 0, 0, cv::INTER_AREA);
      Sample s{IntegralImage(crop), 0};
      s.norm = c.norm_factor(s.ii, {0, 0});
      if (s.norm > 0 && accepted(s)) negs.push_back(std::move(s));
    }
    StageReport rep;
    rep.stage = stage + 1;
    rep.positives = static_cast<int>(p_stage.size());
    rep.negatives = static_cast<int>(negs.size());
    rep.background_acceptance = static_cast<double>(negs.size()) / static_cast<double>(std::max<long>(1, draws));
    if (static_cast<int>(negs.size()) < std::max(10, want_neg / 10) || p_stage.empty()) {
      // The cascade already rejects (nearly) every background window.
      if (progress) progress(rep);
      if (report) report->push_back(rep);
      break;
    }
    const int n = static_cast<int>(p_stage.size() + negs.size());
    cv::Mat values(n, nf, CV_32F);
    std::vector<int> labels(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const bool is_pos = i < static_cast<int>(p_stage.size());
      const Sample& s = is_pos ? *p_stage[static_cast<std::size_t>(i)] : negs[static_cast<std::size_t>(i) - p_stage.size()];
      labels[static_cast<std::size_t>(i)] = is_pos ? 1 : -1;
      auto* row = values.ptr<float>(i);
      for (int j = 0; j < nf; ++j) row[j] = c.feature_value(j, s.ii, {0, 0}, s.norm);
    }
    c.stages.push_back(train_stage(values, labels, ids, opt.stage, &rep.stats));
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (progress) progress(rep);
    if (report) report->push_back(rep);
  }
  compact_features(c);
  return c;
}

}  // namespace percept::vision
