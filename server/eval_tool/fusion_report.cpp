// The text table and the JSON of percept-eval fusion.
#include <sstream>

#include <fmt/format.h>

#include "eval_tool/fusion_eval.hpp"

namespace percept::eval {

namespace {

const char* const kSensors[] = {"camera", "ir", "fused"};

std::string cell(const ErrorStats& s) {
  return s.n ? fmt::format("{:6.2f} {:6.2f}", s.mean_abs(), s.rms()) : fmt::format("{:>6} {:>6}", "-", "-");
}

std::string stats_json(const ErrorStats& s) {
  return fmt::format("{{\"n\": {}, \"mean_abs\": {:.4f}, \"rms\": {:.4f}}}", s.n, s.mean_abs(), s.rms());
}

}  // namespace

std::string fusion_table(const FusionEvalResult& r) {
  std::ostringstream out;
  out << fmt::format("{:<8} {:>5} | {:^13} {:^13} {:^13} | {:^13} {:^13} {:^13}\n", "band cm", "n", "range camera",
                     "range ir", "range fused", "bearing cam", "bearing ir", "bearing fused");
  out << fmt::format("{:<8} {:>5} | {:^13} {:^13} {:^13} | {:^13} {:^13} {:^13}\n", "", "", "mae  rms", "mae  rms",
                     "mae  rms", "mae  rms", "mae  rms", "mae  rms");
  for (const BandRow& b : r.rows) {
    out << fmt::format("{:<8} {:>5} | {} {} {} | {} {} {}\n", b.band, std::max(b.range[kCamera].n, b.range[kIr].n),
                       cell(b.range[kCamera]), cell(b.range[kIr]), cell(b.range[kFused]), cell(b.bearing[kCamera]),
                       cell(b.bearing[kIr]), cell(b.bearing[kFused]));
  }
  out << fmt::format(
      "errors in cm and degrees (mean absolute, RMS); bands by true distance, objects seen by both the camera and an "
      "IR beam; shadow: seen by a beam, not in the image.\ntruth objects {}: camera matched {}, IR matched {}, "
      "camera only {}, shadow {}\n",
      r.truths, r.camera_matched, r.ir_matched, r.camera_only, r.shadow);
  return out.str();
}

std::string fusion_json(const FusionEvalResult& r, const FusionEvalOptions& o) {
  std::ostringstream js;
  js << fmt::format("{{\"seed\": {}, \"scenes\": {}, \"lux\": {}, \"truths\": {}, \"camera_matched\": {}, "
                    "\"ir_matched\": {}, \"camera_only\": {}, \"shadow\": {}, \"bands\": [",
                    o.seed, o.scenes, o.lux, r.truths, r.camera_matched, r.ir_matched, r.camera_only, r.shadow);
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const BandRow& b = r.rows[i];
    js << (i ? ", " : "") << "{\"band\": \"" << b.band << "\"";
    for (int k = 0; k < 3; ++k) {
      js << ", \"range_" << kSensors[k] << "\": " << stats_json(b.range[k]) << ", \"bearing_" << kSensors[k]
         << "\": " << stats_json(b.bearing[k]);
    }
    js << "}";
  }
  js << "]}\n";
  return js.str();
}

}  // namespace percept::eval
