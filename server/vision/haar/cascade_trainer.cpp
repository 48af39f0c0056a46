#include "vision/haar/cascade_trainer.hpp"

#include <algorithm>
#include <cmath>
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

std::optional<cv::Rect> object_crop(const cv::Rect& box, cv::Point centre, double margin, cv::Size image, double outside,
                                    double aspect) {
  const int h = static_cast<int>(std::max(static_cast<double>(box.height), box.width / aspect) * (1 + margin));
  const int w = static_cast<int>(h * aspect);
  const cv::Rect crop(centre.x - w / 2, centre.y - h / 2, w, h);
  const int rx = static_cast<int>(outside * w), ry = static_cast<int>(outside * h);
  const cv::Rect allowed(-rx, -ry, image.width + 2 * rx, image.height + 2 * ry);
  if ((crop & allowed) != crop) return std::nullopt;
  return crop;
}

cv::Rect object_box(const cv::Rect& w, double margin) {
  const double f = 1.0 / (1.0 + margin);
  const double x0 = w.x + w.width * (1 - f) / 2, y0 = w.y + w.height * (1 - f) / 2;
  return {cv::Point(static_cast<int>(std::lround(x0)), static_cast<int>(std::lround(y0))),
          cv::Point(static_cast<int>(std::lround(x0 + w.width * f)), static_cast<int>(std::lround(y0 + w.height * f)))};
}

cv::Mat crop_with_border(const cv::Mat& image, const cv::Rect& r) {
  return (r & cv::Rect({0, 0}, image.size())) == r ? image(r).clone() : window_pixels(image, r);
}

cv::Mat window_pixels(const cv::Mat& image, const cv::Rect& r) {
  const cv::Rect inside = r & cv::Rect({0, 0}, image.size());
  if (inside == r) return image(r);
  cv::Mat out;
  cv::copyMakeBorder(image(inside), out, inside.y - r.y, r.br().y - inside.br().y, inside.x - r.x, r.br().x - inside.br().x,
                     cv::BORDER_REPLICATE);
  return out;
}

bool clear_of(const cv::Rect& window, const std::vector<cv::Rect>& objects) {
  for (const auto& a : objects) {
    if ((window & a).area() * 5 >= window.area()) return false;
  }
  return true;
}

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
    std::vector<const Sample*> p_stage;
    for (const auto& s : pos) {
      if (c.accepts(s.ii, {0, 0})) p_stage.push_back(&s);
    }
    // Hard negatives: background windows the cascade still accepts, drawn
    // from the backgrounds' image pyramids (one resize and one integral image
    // per scale, then many random windows) in a seeded random order, taking
    // at most a few from each scale of each image for variety.
    std::vector<Sample> negs;
    long draws = 0;
    std::vector<std::size_t> order(backgrounds.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    const int per_scale = std::max(1, want_neg / 40);
    cv::Mat scaled;
    for (std::size_t pass = 0; static_cast<int>(negs.size()) < want_neg && draws < opt.max_negative_draws && pass < 8; ++pass) {
      for (std::size_t bi : order) {
        if (static_cast<int>(negs.size()) >= want_neg || draws >= opt.max_negative_draws) break;
        const Background& b = backgrounds[bi];
        std::uniform_real_distribution<double> u(0, 1);
        const double max_scale = std::min({12.0, static_cast<double>(b.grey.cols) / opt.window.width,
                                           static_cast<double>(b.grey.rows) / opt.window.height});
        if (max_scale < 1) continue;
        for (int visit = 0; visit < 3 && static_cast<int>(negs.size()) < want_neg; ++visit) {
          const double scale = std::exp(u(rng) * std::log(max_scale));  // log-uniform: every object size alike
          const cv::Size sz(static_cast<int>(b.grey.cols / scale), static_cast<int>(b.grey.rows / scale));
          if (sz.width < opt.window.width || sz.height < opt.window.height) continue;
          cv::resize(b.grey, scaled, sz, 0, 0, cv::INTER_AREA);
          const IntegralImage ii(scaled);
          // Random windows of this scale (not a raster: neighbours are alike).
          std::uniform_int_distribution<int> px(0, sz.width - opt.window.width), py(0, sz.height - opt.window.height);
          int taken = 0;
          for (int k = 0; k < 4000 && taken < per_scale; ++k) {
            const int x = px(rng), y = py(rng);
            ++draws;
            if (!c.accepts(ii, {x, y})) continue;
            const cv::Rect in_original(static_cast<int>(x * scale), static_cast<int>(y * scale),
                                       static_cast<int>(opt.window.width * scale), static_cast<int>(opt.window.height * scale));
            if (!clear_of(in_original, b.avoid)) continue;
            Sample smp{IntegralImage(scaled(cv::Rect(x, y, opt.window.width, opt.window.height)).clone()), 0};
            smp.norm = c.norm_factor(smp.ii, {0, 0});
            if (smp.norm > 0) {
              negs.push_back(std::move(smp));
              ++taken;
            }
          }
        }
      }
    }
    StageReport rep;
    rep.stage = stage + 1;
    rep.positives = static_cast<int>(p_stage.size());
    rep.negatives = static_cast<int>(negs.size());
    rep.background_acceptance = static_cast<double>(negs.size()) / static_cast<double>(std::max<long>(1, draws));
    if (static_cast<int>(negs.size()) < std::max(10, want_neg / 10) || p_stage.empty()) {
      // The cascade already rejects (nearly) every background window: this
      // stage is not trained (its report has no stumps).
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
