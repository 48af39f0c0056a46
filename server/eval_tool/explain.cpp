#include "eval_tool/explain.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <tuple>

#include "eval_tool/detection_eval.hpp"
#include "vision/haar/cascade_trainer.hpp"

namespace percept::eval {
namespace {

std::string rect(const cv::Rect& r) {
  char s[48];
  std::snprintf(s, sizeof s, "%d,%d %dx%d", r.x, r.y, r.width, r.height);
  return s;
}

// "object N (IoU x)": the labelled object of `names` `box` overlaps most, or "".
std::string on_object(const cv::Rect& box, const std::vector<vision::VocObject>& truth, const std::vector<std::string>& names) {
  double best = 0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (std::find(names.begin(), names.end(), truth[i].name) == names.end()) continue;
    const double v = iou(box, truth[i].box);
    if (v > best) std::tie(best, at) = std::tie(v, i);
  }
  if (best <= 0) return "";
  char s[40];
  std::snprintf(s, sizeof s, "  on object %zu (IoU %.2f)", at, best);
  return s;
}

const char* source_name(vision::Candidate::Source s) {
  switch (s) {
    case vision::Candidate::Source::kCascade: return "cascade";
    case vision::Candidate::Source::kEdgeRegion: return "edge region";
    case vision::Candidate::Source::kMarker: return "marker";
  }
  return "?";
}

}  // namespace

std::string explain(const std::string& heading, const std::vector<vision::VocObject>& truth,
                    const std::vector<vision::ClassModel>& models, const std::vector<vision::ModelStats>& stats,
                    const std::vector<vision::Detection>& detections) {
  std::ostringstream out;
  out << heading << "\n";
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const auto& o = truth[i];
    out << "  object " << i << ": " << o.name << (o.team.empty() ? "" : " " + o.team) << " " << rect(o.box)
        << (o.difficult ? "  (difficult: nobody must find it)" : "") << "\n";
  }
  for (std::size_t m = 0; m < models.size() && m < stats.size(); ++m) {
    const auto& info = models[m].info;
    out << info.cls << ": " << stats[m].candidates.size() << " candidates\n";
    for (const auto& c : stats[m].candidates) {
      char line[160];
      std::snprintf(line, sizeof line, "  %-11s window %-16s support %3d  decision %+.3f", source_name(c.source),
                    rect(c.window).c_str(), c.support, c.decision);
      out << line << (c.decision <= 0 ? "  rejected by the SVM stage" : c.kept ? "  kept" : "  suppressed")
          << (c.part ? " (a part)" : "");
      if (c.box) out << "  box " << rect(*c.box);
      out << on_object(c.box.value_or(vision::object_box(c.window, info.margin)), truth, info.voc_names) << "\n";
    }
    for (const auto& d : detections) {
      if (d.cls != info.cls) continue;
      char line[96];
      std::snprintf(line, sizeof line, "  detection %s confidence %.2f", rect(d.box).c_str(), d.confidence);
      out << line << (d.team.empty() ? "" : " team " + d.team) << on_object(d.box, truth, info.voc_names) << "\n";
    }
  }
  return out.str();
}

}  // namespace percept::eval
