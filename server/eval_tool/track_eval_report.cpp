// The figures of percept-eval tracks as a text table and as JSON.
#include <fmt/format.h>

#include "eval_tool/track_eval.hpp"

namespace percept::eval {
namespace {

std::string class_row(const char* name, const ClassFigures& f, std::uint32_t frames) {
  const double per_1000 = frames ? 1000.0 * static_cast<double>(f.id_switches) / frames : 0;
  return fmt::format("{:<8} {:>8} {:>11} {:>14.1f} {:>15.1f} {:>9}\n", name, f.matched, f.id_switches, per_1000,
                     f.velocity_rms_cm_s, f.velocity_samples);
}

std::string class_json(const ClassFigures& f) {
  return fmt::format(R"({{"matched": {}, "id_switches": {}, "velocity_rms_cm_s": {:.3f}, "velocity_samples": {}}})",
                     f.matched, f.id_switches, f.velocity_rms_cm_s, f.velocity_samples);
}

}  // namespace

std::string table(const TrackEvalResult& r) {
  std::string out = fmt::format("percept-eval tracks: seed {}, {} frames\n", r.seed, r.frames);
  out += fmt::format("{:<8} {:>8} {:>11} {:>14} {:>15} {:>9}\n", "class", "matched", "id switches", "per 1000 frames",
                     "velocity RMS", "samples");
  out += class_row("ball", r.ball, r.frames);
  out += class_row("robots", r.robots, r.frames);
  out += fmt::format("id switches per 1000 frames (both): {:.1f}\n", r.id_switches_per_1000_frames);
  out += fmt::format("velocity RMS in cm/s, over confirmed tracks of at least {} frames, against the truth\n",
                     kSettledFrames);
  if (r.withheld == 0) {
    out += "occlusion: not run (the ball never had a confirmed track in the run's second half)\n";
  } else {
    out += fmt::format("occlusion: ball detections withheld in frames {}..{}: track {} {} (after: {})\n",
                       r.withheld_from, r.withheld_from + r.withheld - 1, r.id_before, r.kept ? "kept" : "LOST",
                       r.id_after ? fmt::format("track {}", r.id_after) : std::string("ball not seen again"));
  }
  const auto& t = r.track_figures;
  out += fmt::format("tracks started {}, ended {}, resets {}, bad objects {}; stages {:.2f} ms a frame\n", t.started,
                     t.ended, t.resets, t.bad_objects, r.ms_per_frame);
  return out;
}

std::string json(const TrackEvalResult& r) {
  return fmt::format(
      R"({{"seed": {}, "frames": {}, "ball": {}, "robots": {}, "id_switches_per_1000_frames": {:.3f}, )"
      R"("occlusion": {{"withheld_from": {}, "withheld_frames": {}, "id_before": {}, "id_after": {}, "kept": {}}}, )"
      R"("tracks_started": {}, "tracks_ended": {}, "stage_ms_per_frame": {:.3f}}})"
      "\n",
      r.seed, r.frames, class_json(r.ball), class_json(r.robots), r.id_switches_per_1000_frames, r.withheld_from,
      r.withheld, r.id_before, r.id_after, r.kept ? "true" : "false", r.track_figures.started, r.track_figures.ended,
      r.ms_per_frame);
}

}  // namespace percept::eval
