#include "eval_tool/detection_eval.hpp"

#include <algorithm>
#include <tuple>

#include <opencv2/imgproc.hpp>

namespace percept::eval {

double iou(const cv::Rect& a, const cv::Rect& b) {
  const double i = (a & b).area(), uni = a.area() + b.area() - i;
  return uni > 0 ? i / uni : 0.0;  // two empty boxes overlap not at all
}

namespace {

int height_bucket(int h) {
  for (int edge : {64, 32, 16}) {
    if (h >= edge) return edge;
  }
  return 8;
}

}  // namespace

void score(const vision::ModelInfo& m, const std::vector<vision::VocObject>& truth,
           const std::vector<vision::Detection>& dets, const vision::ModelStats& st, Tally& t) {
  ++t.images;
  t.cascade_ms += st.cascade_ms;
  t.prior_ms += st.prior_ms;
  t.channel_ms += st.channel_ms;
  t.resize_ms += st.scan.resize_ms;
  t.integral_ms += st.scan.integral_ms;
  t.windows_ms += st.scan.windows_ms;
  t.band_pixels += st.scan.band_pixels;
  t.svm_ms += st.svm_ms;
  t.windows += st.scan.windows;
  t.cascade_accepted += st.cascade_accepted;
  t.svm_rejected += st.svm_rejected;
  t.edge_candidates += st.edge_candidates;
  t.marker_candidates += st.marker_candidates;
  if (t.rejected_at.size() < st.scan.rejected_at.size()) t.rejected_at.resize(st.scan.rejected_at.size(), 0);
  for (std::size_t i = 0; i < st.scan.rejected_at.size(); ++i) t.rejected_at[i] += st.scan.rejected_at[i];

  std::vector<const vision::VocObject*> gt;
  for (const auto& o : truth) {
    if (std::find(m.voc_names.begin(), m.voc_names.end(), o.name) != m.voc_names.end()) gt.push_back(&o);
  }
  std::vector<int> match(gt.size(), -1);  // detection index per object
  t.missed.clear();
  t.false_alarm_boxes.clear();
  t.wrong_team.clear();
  // Best IoU first: every (detection, object) pair above 0.5, sorted.
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t d = 0; d < dets.size(); ++d) {
    if (dets[d].cls != m.cls) continue;
    for (std::size_t k = 0; k < gt.size(); ++k) {
      const double v = iou(dets[d].box, gt[k]->box);
      if (v >= 0.5) pairs.emplace_back(v, d, k);
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) { return std::get<0>(a) > std::get<0>(b); });
  std::vector<bool> det_used(dets.size(), false);
  for (const auto& [v, d, k] : pairs) {
    if (det_used[d] || match[k] >= 0) continue;
    det_used[d] = true;
    match[k] = static_cast<int>(d);
  }
  for (std::size_t d = 0; d < dets.size(); ++d) {
    if (dets[d].cls == m.cls && !det_used[d]) {
      ++t.false_alarms;
      t.false_alarms_team_unknown += !m.teams.empty() && dets[d].team.empty();
      t.false_alarm_boxes.push_back(dets[d].box);
      const bool on_hidden = std::any_of(gt.begin(), gt.end(), [&](const vision::VocObject* o) {
        return o->difficult && (o->box & dets[d].box).area() >= kOnHidden * dets[d].box.area();
      });
      t.false_alarms_on_hidden += on_hidden;
    }
  }
  for (std::size_t k = 0; k < gt.size(); ++k) {
    if (gt[k]->difficult) continue;
    ++t.must;
    const bool seen = gt[k]->team.empty() || vision::team_visible(*gt[k]);
    t.must_marker_seen += seen;
    auto& bucket = t.by_height[height_bucket(gt[k]->box.height)];
    ++bucket.first;
    if (match[k] < 0) {
      t.missed.push_back(gt[k]->box);
      continue;
    }
    ++t.found;
    ++bucket.second;
    const auto& det = dets[static_cast<std::size_t>(match[k])];
    t.team_unknown += !gt[k]->team.empty() && det.team.empty();
    if (gt[k]->team.empty() || det.team == gt[k]->team || (!seen && det.team.empty())) {
      ++t.classified;
      t.classified_marker_seen += seen;
    } else {
      t.wrong_team.push_back(gt[k]->box);
    }
  }
}

std::array<ErrorBoxes, 3> errors_of(const Tally& t) {
  return {{{"miss", &t.missed}, {"false_alarm", &t.false_alarm_boxes}, {"wrong_team", &t.wrong_team}}};
}

void draw_errors(cv::Mat& image, const Tally& t, const std::vector<vision::Detection>& dets, const std::string& cls) {
  for (const auto& d : dets) {
    if (d.cls == cls) cv::rectangle(image, d.box, cv::Scalar(255, 255, 255), 1);
  }
  const cv::Scalar colours[] = {{0, 0, 255}, {255, 0, 255}, {0, 255, 255}};  // per errors_of kind: red, magenta, yellow
  const auto errors = errors_of(t);
  for (std::size_t e = 0; e < errors.size(); ++e) {
    const cv::Scalar& colour = colours[e];
    for (const auto& b : *errors[e].boxes) {
      cv::rectangle(image, b, colour, 3);
      cv::putText(image, cls, {b.x + 3, std::max(12, b.y + 14)}, cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1);
    }
  }
}

}  // namespace percept::eval
