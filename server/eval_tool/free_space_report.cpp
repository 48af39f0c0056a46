// percept-eval free-space: its table and JSON.
#include <sstream>

#include <fmt/format.h>

#include "eval_tool/free_space_eval.hpp"

namespace percept::eval {
namespace {

double pct(std::uint64_t a, std::uint64_t b) { return b ? 100.0 * static_cast<double>(a) / static_cast<double>(b) : 0.0; }

struct Figures {
  double right, coverage, free_precision, free_recall, occ_precision, occ_recall, footprint_frames, footprint_cells, ms;
};

Figures figures(const CellCounts& c) {
  const std::uint64_t called = c.ff + c.fo + c.of + c.oo, all = called + c.fu + c.ou;
  return {pct(c.ff + c.oo, called),     pct(called, all),
          pct(c.ff, c.ff + c.of),       pct(c.ff, c.ff + c.fo + c.fu),
          pct(c.oo, c.oo + c.fo),       pct(c.oo, c.of + c.oo + c.ou),
          pct(c.footprint_free_frames, c.footprint_frames), pct(c.footprint_cells_free, c.footprint_cells),
          c.frames ? c.stage_ms / static_cast<double>(c.frames) : 0.0};
}

std::string row(const std::string& name, const CellCounts& c) {
  const Figures f = figures(c);
  return fmt::format("| {} | {:.2f} % | {:.1f} % | {:.1f} / {:.1f} % | {:.1f} / {:.1f} % | {:.2f} % | {:.2f} % | {:.3f} |\n",
                     name, f.right, f.coverage, f.free_precision, f.free_recall, f.occ_precision, f.occ_recall,
                     f.footprint_frames, f.footprint_cells, f.ms);
}

std::string json_counts(const CellCounts& c) {
  const Figures f = figures(c);
  return fmt::format(
      "{{\"frames\": {}, \"cells_right_pct\": {:.3f}, \"coverage_pct\": {:.3f}, \"free_precision_pct\": {:.3f}, "
      "\"free_recall_pct\": {:.3f}, \"occupied_precision_pct\": {:.3f}, \"occupied_recall_pct\": {:.3f}, "
      "\"footprint_called_free_frames_pct\": {:.3f}, \"footprint_cells_called_free_pct\": {:.3f}, \"stage_ms\": {:.4f}, "
      "\"interest_ball_found_pct\": {:.3f}, \"interest_goal_found_pct\": {:.3f}, \"interest_false_per_frame\": {:.4f}}}",
      c.frames, f.right, f.coverage, f.free_precision, f.free_recall, f.occ_precision, f.occ_recall, f.footprint_frames,
      f.footprint_cells, f.ms, pct(c.ball_found, c.ball_frames), pct(c.goal_found, c.goal_frames),
      c.frames ? static_cast<double>(c.peaks_on_nothing) / static_cast<double>(c.frames) : 0.0);
}

}  // namespace

std::string free_space_table(const FreeSpaceEvalResult& r, const FreeSpaceEvalOptions& o) {
  std::ostringstream s;
  s << fmt::format("free space: seed {}, {} scenes per condition, floor model of {} banks (capture seed {}), "
                   "truth free = no footprint and >= {:.0f} % clear carpet\n\n",
                   o.seed, o.images, r.banks, o.capture_seed, 100 * o.min_clear);
  s << "| light | cells right | evaluated | free precision / recall | occupied precision / recall | "
       "frames with a footprint cell called free | footprint cells called free | stage ms |\n"
       "|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : r.conditions) s << row(c.name, c.counts);
  s << row("all", r.all);
  const CellCounts& a = r.all;
  s << fmt::format("\ninterest operator (eq. 6): peak on the ball in {:.1f} % of {} frames with a ball in the grid, on a goal in "
                   "{:.1f} % of {} with a goal; of {} peaks, {:.1f} % on the ball, {:.1f} % on a goal, {:.1f} % on a robot "
                   "or obstacle, {:.1f} % on nothing ({:.3f} false finds a frame)\n",
                   pct(a.ball_found, a.ball_frames), a.ball_frames, pct(a.goal_found, a.goal_frames), a.goal_frames, a.peaks,
                   pct(a.peaks_on_ball, a.peaks), pct(a.peaks_on_goal, a.peaks), pct(a.peaks_on_robot, a.peaks),
                   pct(a.peaks_on_nothing, a.peaks), a.frames ? static_cast<double>(a.peaks_on_nothing) / static_cast<double>(a.frames) : 0.0);
  s << fmt::format("reassurance (3.8, 8 ball and 4 goal templates): the peak named a ball {} times, {:.1f} % of them "
                   "right; a goal {} times, {:.1f} % right; the ball named at the peak in {:.1f} % of the frames with a ball "
                   "in the grid\n", a.named_ball, pct(a.named_ball_right, a.named_ball), a.named_goal,
                   pct(a.named_goal_right, a.named_goal), pct(a.named_ball_right, a.ball_frames));
  if (o.compare_detector) {
    s << fmt::format("the cascade detector on the same scenes: the ball found (IoU >= 0.5) in {:.1f} % of those frames, "
                     "the goal in {:.1f} %; {:.3f} false balls or goals a frame\n",
                     pct(a.detector_ball_found, a.ball_frames), pct(a.detector_goal_found, a.goal_frames),
                     a.frames ? static_cast<double>(a.detector_false) / static_cast<double>(a.frames) : 0.0);
  }
  s << fmt::format("\nclear floor (Fig. 3b-c): the pattern over the cells (each cell's median over 12 views), its robust "
                   "spread (1.4826 MAD over the median): the paper's D against the row's template {:.3f}; D against the "
                   "template brought to each cell's colour {:.3f}; the floor D over E {:.3f}\n\n",
                   r.before_cv, r.cell_template_cv, r.after_cv);
  s << "| lighting (Fig. 6) | cells free, first tenth | last tenth | mean D/E, first | last | frames not followed |\n"
       "|---|---|---|---|---|---|\n";
  for (const auto& l : r.lighting) {
    s << fmt::format("| {} | {:.1f} % | {:.1f} % | {:.3f} | {:.3f} | {} |\n", l.name, 100 * l.start_free, 100 * l.end_free,
                     l.start_n, l.end_n, l.held);
  }
  s << "\n| screen to floor: tilt | grid row | floor ahead (cm) | eq. 10-11 error, centre (cm) | eq. 10-11, edge | "
       "pinhole model, edge | pinhole without k1, k2, edge |\n|---|---|---|---|---|---|---|\n";
  for (const auto& p : r.screen_to_floor) {
    s << fmt::format("| {:.0f} | {} | {:.1f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} |\n", p.tilt_deg, p.row, p.true_ahead_cm,
                     p.paper_centre_cm, p.paper_edge_cm, p.pinhole_edge_cm, p.undistorted_edge_cm);
  }
  return s.str();
}

std::string free_space_json(const FreeSpaceEvalResult& r, const FreeSpaceEvalOptions& o) {
  std::ostringstream s;
  s << fmt::format("{{\"seed\": {}, \"capture_seed\": {}, \"images_per_condition\": {}, \"min_clear\": {}, \"banks\": {}, ",
                   o.seed, o.capture_seed, o.images, o.min_clear, r.banks);
  s << "\"conditions\": [";
  for (std::size_t i = 0; i < r.conditions.size(); ++i) {
    s << (i ? ", " : "") << "{\"name\": \"" << r.conditions[i].name << "\", \"figures\": " << json_counts(r.conditions[i].counts)
      << "}";
  }
  s << "], \"all\": " << json_counts(r.all);
  s << fmt::format(", \"clear_floor_cv_before\": {:.4f}, \"clear_floor_cv_cell_templates\": {:.4f}, "
                   "\"clear_floor_cv_after\": {:.4f}, \"lighting\": [", r.before_cv, r.cell_template_cv, r.after_cv);
  for (std::size_t i = 0; i < r.lighting.size(); ++i) {
    const auto& l = r.lighting[i];
    s << (i ? ", " : "")
      << fmt::format("{{\"name\": \"{}\", \"start_free\": {:.4f}, \"end_free\": {:.4f}, \"start_n\": {:.4f}, "
                     "\"end_n\": {:.4f}, \"held\": {}}}", l.name, l.start_free, l.end_free, l.start_n, l.end_n, l.held);
  }
  s << "]}\n";
  return s.str();
}

}  // namespace percept::eval
