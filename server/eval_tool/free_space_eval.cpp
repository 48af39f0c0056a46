#include "eval_tool/free_space_eval.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "freespace/floor_capture.hpp"
#include "freespace/free_space_stage.hpp"
#include "freespace/sad.hpp"
#include "freespace/screen_to_floor.hpp"
#include "render/floor_truth.hpp"
#include "render/renderer.hpp"
#include "eval_tool/box_overlap.hpp"
#include "world/world_generator.hpp"

namespace percept::eval {
namespace {

using freespace::FloorModel;

sim::Renderer make_renderer(const FreeSpaceEvalOptions& o) { return sim::Renderer(o.intrinsics, o.head, sim::FieldSpec{}); }

grid::CellGrid make_grid(const FreeSpaceEvalOptions& o) {
  return grid::CellGrid(static_cast<int>(o.config.rows), static_cast<int>(o.config.cols),
                        {o.intrinsics.width_px, o.intrinsics.height_px});
}

FloorModel capture_model(const FreeSpaceEvalOptions& o, bool uneven, const Progress& progress) {
  const sim::Renderer renderer = make_renderer(o);
  const grid::CellGrid grid = make_grid(o);
  FloorModel model{grid.rows(), grid.cols(), grid.image(), {}};
  std::uint32_t k = 0;
  for (double tilt : o.capture_tilts) {
    freespace::CaptureInput in;
    in.tilt_deg = tilt;
    in.polynomial_degree = static_cast<int>(o.config.polynomial_degree);
    in.row_step = static_cast<int>(o.config.row_step);
    in.row_has_floor = freespace::rows_with_floor(renderer.camera(), o.head, grid, 0, tilt, o.config.max_range_cm);
    for (std::uint32_t i = 0; i < std::max<std::uint32_t>(1, o.config.capture_frames); ++i, ++k) {
      const std::uint64_t seed = sim::dataset_image_seed(o.capture_seed, k);
      sim::RenderOptions ro;
      ro.lux = o.capture_lux;
      ro.uneven_lighting = uneven;
      in.images.push_back(renderer.render(sim::clear_floor_world(seed, tilt), ro, seed).image);
    }
    auto bank = freespace::capture_bank(in, grid);
    if (bank) model.put(std::move(bank).value());
    if (progress) progress("capture", static_cast<std::uint32_t>(model.banks.size()), static_cast<std::uint32_t>(o.capture_tilts.size()));
  }
  return model;
}

// The box overlaps a cell the stage evaluated (not unknown).
bool in_evaluated_grid(const v1::FreeSpaceGrid& g, const grid::CellGrid& grid, const cv::Rect& box) {
  for (int i = 0; i < grid.count() && i < static_cast<int>(g.cells().size()); ++i) {
    if (static_cast<unsigned char>(g.cells()[static_cast<std::size_t>(i)]) != 2 &&
        (grid.cell(i / grid.cols(), i % grid.cols()) & box).area() > 0) return true;
  }
  return false;
}

// Where the interest operator's peak fell: on the ball, a goal, a robot or obstacle, or nothing.
void score_interest(const v1::Frame& out, const sim::RenderedFrame& f, const grid::CellGrid& grid, CellCounts& c) {
  const auto& g = out.free_space();
  const auto in_grid = [&](const cv::Rect& box) { return in_evaluated_grid(g, grid, box); };
  bool ball = false, goal = false;
  for (const auto& o : f.objects) {
    ball = ball || (o.kind == sim::Kind::kBall && o.visible_fraction >= 0.5 && in_grid(o.box));
    goal = goal || (o.kind == sim::Kind::kGoal && o.visible_fraction >= 0.5 && in_grid(o.box));
  }
  c.ball_frames += ball;
  c.goal_frames += goal;
  if (!g.has_interest()) return;
  ++c.peaks;
  const cv::Rect cell = grid.cell(static_cast<int>(g.interest().cell()) / grid.cols(), static_cast<int>(g.interest().cell()) % grid.cols());
  bool on_ball = false, on_goal = false, on_other = false;
  for (const auto& o : f.objects) {
    if ((o.box & cell).area() == 0) continue;
    on_ball = on_ball || o.kind == sim::Kind::kBall;
    on_goal = on_goal || o.kind == sim::Kind::kGoal;
    on_other = on_other || (o.kind != sim::Kind::kBall && o.kind != sim::Kind::kGoal);
  }
  const cv::Rect around(cell.x - cell.width / 2, cell.y - cell.height / 2, 2 * cell.width, 2 * cell.height);
  const std::string& label = g.interest().label();
  bool near_ball = false, near_goal = false;
  for (const auto& o : f.objects) {
    near_ball = near_ball || (o.kind == sim::Kind::kBall && (o.box & around).area() > 0);
    near_goal = near_goal || (o.kind == sim::Kind::kGoal && (o.box & around).area() > 0);
  }
  c.named_ball += label == "ball";
  c.named_ball_right += label == "ball" && near_ball;
  c.named_goal += label == "goal";
  c.named_goal_right += label == "goal" && near_goal;
  c.ball_found += ball && on_ball;
  c.goal_found += goal && on_goal;
  c.peaks_on_ball += on_ball;
  c.peaks_on_goal += on_goal && !on_ball;
  c.peaks_on_robot += on_other && !on_ball && !on_goal;
  c.peaks_on_nothing += !on_ball && !on_goal && !on_other;
}

// The detector's balls and goals against the truth of the scene.
void score_detector(const v1::Frame& out, const sim::RenderedFrame& f, const grid::CellGrid& grid, CellCounts& c) {
  const auto in_grid = [&](const cv::Rect& box) { return in_evaluated_grid(out.free_space(), grid, box); };
  const auto box_of = [](const v1::Object& o) {
    return cv::Rect(o.box().x_px(), o.box().y_px(), o.box().width_px(), o.box().height_px());
  };
  bool ball = false, goal = false;  // per frame, as the peak is
  for (const auto& t : f.objects) {
    if ((t.kind != sim::Kind::kBall && t.kind != sim::Kind::kGoal) || t.visible_fraction < 0.5 || !in_grid(t.box)) continue;
    const v1::ObjectKind kind = t.kind == sim::Kind::kBall ? v1::BALL : v1::GOAL;
    bool found = false;
    for (const auto& o : out.objects()) found = found || (o.kind() == kind && iou(box_of(o), t.box) >= 0.5);
    (t.kind == sim::Kind::kBall ? ball : goal) |= found;
  }
  c.detector_ball_found += ball;
  c.detector_goal_found += goal;
  for (const auto& o : out.objects()) {
    if (o.kind() != v1::BALL && o.kind() != v1::GOAL) continue;
    bool real = false;
    for (const auto& t : f.objects) {
      const bool same = (o.kind() == v1::BALL) == (t.kind == sim::Kind::kBall) && (t.kind == sim::Kind::kBall || t.kind == sim::Kind::kGoal);
      real = real || (same && iou(box_of(o), t.box) >= 0.5);
    }
    c.detector_false += !real;
  }
}

void score(const v1::Frame& out, const sim::FloorCellTruth& t, double min_clear, CellCounts& c) {
  const std::string& cells = out.free_space().cells();
  bool any_fp = false, fp_free = false;
  for (int i = 0; i < static_cast<int>(cells.size()); ++i) {
    const int p = static_cast<unsigned char>(cells[static_cast<std::size_t>(i)]);
    if (t.free(i, min_clear)) {
      (p == 1 ? c.ff : p == 0 ? c.fo : c.fu)++;
    } else {
      (p == 1 ? c.of : p == 0 ? c.oo : c.ou)++;
    }
    if (t.footprint[static_cast<std::size_t>(i)]) {
      any_fp = true;
      ++c.footprint_cells;
      if (p == 1) {
        fp_free = true;
        ++c.footprint_cells_free;
      }
    }
  }
  ++c.frames;
  c.footprint_frames += any_fp;
  c.footprint_free_frames += fp_free;
}

pipeline::FrameContext context_of(const sim::RenderedFrame& f, std::uint64_t number) {
  pipeline::FrameContext ctx;
  ctx.camera.image = f.image;
  ctx.camera.number = number;
  ctx.head = pipeline::HeadPoseDeg{f.pan_deg, f.tilt_deg};
  return ctx;
}

// Templates of the ball and the goal from several positions (3.8): crops of
// whole balls and goals in views of their own seed.
freespace::Reassurance sim_templates(const FreeSpaceEvalOptions& o) {
  const sim::Renderer renderer = make_renderer(o);
  freespace::Reassurance r;
  int balls = 0, goals = 0;
  sim::RandomWorldOptions wo;
  wo.goal_view_probability = 0.5;
  for (std::uint32_t i = 0; i < 400 && (balls < 8 || goals < 4); ++i) {
    const std::uint64_t s = sim::dataset_image_seed(o.capture_seed + 1, i);
    const sim::RenderedFrame f = renderer.render(sim::random_world(s, wo), {}, s);
    for (const auto& t : f.objects) {
      const bool ball = t.kind == sim::Kind::kBall && t.visible_fraction >= 0.99 && t.box.height >= 10 && balls < 8;
      const bool goal = t.kind == sim::Kind::kGoal && t.visible_fraction >= 0.9 && t.box.height >= 10 && goals < 4;
      if (!ball && !goal) continue;
      const cv::Rect crop = cv::Rect(t.box.x - t.box.width / 4, t.box.y - t.box.height / 4, t.box.width * 3 / 2,
                                     t.box.height * 3 / 2) & cv::Rect(0, 0, f.image.cols, f.image.rows);
      r.add(ball ? "ball" : "goal", f.image(crop).clone());
      (ball ? balls : goals)++;
    }
  }
  return r;
}

ConditionResult run_condition(const FreeSpaceEvalOptions& o, const FloorModel& model, const freespace::Reassurance& named,
                              double lux, bool uneven, std::uint64_t seed) {
  const sim::Renderer renderer = make_renderer(o);
  const grid::CellGrid grid = make_grid(o);
  freespace::FreeSpaceStage stage(o.config, model, o.intrinsics, o.head, "");
  stage.set_reassurance(named);
  std::unique_ptr<vision::VisionStage> detector;
  if (o.compare_detector) detector = std::make_unique<vision::VisionStage>(o.vision, o.intrinsics, o.head);
  ConditionResult r;
  r.name = std::to_string(static_cast<int>(lux)) + (uneven ? " lux, uneven" : " lux");
  for (std::uint32_t i = 0; i < o.images; ++i) {
    const std::uint64_t s = sim::dataset_image_seed(seed, i);
    const sim::World w = sim::random_world(s);
    sim::RenderOptions ro;
    ro.lux = lux;
    ro.uneven_lighting = uneven;
    const sim::RenderedFrame f = renderer.render(w, ro, s);
    const sim::FloorCellTruth truth = sim::floor_cell_truth(renderer, w, f, grid);
    pipeline::FrameContext ctx = context_of(f, i);
    stage.reset();  // independent scenes: each is a first frame
    const auto t0 = std::chrono::steady_clock::now();
    stage.process(ctx);
    r.counts.stage_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    score(ctx.out, truth, o.min_clear, r.counts);
    score_interest(ctx.out, f, grid, r.counts);
    if (detector) {
      detector->process(ctx);
      score_detector(ctx.out, f, grid, r.counts);
    }
  }
  return r;
}

float median_of(std::vector<float> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](float x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return std::numeric_limits<float>::quiet_NaN();
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Robust spread of values as a share of their middle: 1.4826 MAD / median.
double robust_cv(const std::vector<float>& v) {
  const float m = median_of(v);
  if (!(m > 0)) return 0;
  std::vector<float> dev;
  for (float x : v) dev.push_back(std::fabs(x - m));
  return 1.4826 * median_of(dev) / m;
}

// Fig. 3b-c: the pattern clear floor makes over the cells (each cell's
// median over 12 views), before normalisation (the paper's D against
// the row's template as captured) and after (D/E), at four tilts.
void normalisation(const FreeSpaceEvalOptions& o, const FloorModel& model, FreeSpaceEvalResult& r) {
  const sim::Renderer renderer = make_renderer(o);
  const grid::CellGrid grid = make_grid(o);
  freespace::FreeSpaceStage stage(o.config, model, o.intrinsics, o.head, "");
  const std::vector<double> tilts{32, 40, 48, 56};  // views whose every row is floor
  double before = 0, after = 0;
  for (std::size_t t = 0; t < tilts.size(); ++t) {
    const freespace::FloorBank* bank = model.bank_for(tilts[t], o.config.tilt_tolerance_deg);
    if (!bank) continue;
    std::vector<std::vector<float>> raw(static_cast<std::size_t>(grid.count())), lit(raw.size()), norm(raw.size());
    for (std::uint32_t i = 0; i < 12; ++i) {
      const std::uint64_t s = sim::dataset_image_seed(o.seed + 7777 + t, i);
      sim::RenderOptions ro;
      ro.lux = o.capture_lux;
      const sim::RenderedFrame f = renderer.render(sim::clear_floor_world(s, tilts[t]), ro, s);
      pipeline::FrameContext ctx = context_of(f, i);
      stage.reset();
      stage.process(ctx);
      for (int k = 0; k < grid.count(); ++k) {
        const int row = k / grid.cols();
        if (!bank->row_has_floor(row)) continue;
        const auto& templ = bank->templates[static_cast<std::size_t>(row)];
        raw[static_cast<std::size_t>(k)].push_back(static_cast<float>(
            freespace::cell_sums(f.image(grid.cell(row, k % grid.cols())), templ, std::nullopt, 255).sad));
        lit[static_cast<std::size_t>(k)].push_back(stage.last_match().sad[static_cast<std::size_t>(k)]);
        norm[static_cast<std::size_t>(k)].push_back(stage.last_match().normalised[static_cast<std::size_t>(k)]);
      }
    }
    std::vector<float> raw_pattern, lit_pattern, norm_pattern;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k].empty()) continue;
      raw_pattern.push_back(median_of(raw[k]));
      lit_pattern.push_back(median_of(lit[k]));
      norm_pattern.push_back(median_of(norm[k]));
    }
    before += robust_cv(raw_pattern) / static_cast<double>(tilts.size());
    r.cell_template_cv += robust_cv(lit_pattern) / static_cast<double>(tilts.size());
    after += robust_cv(norm_pattern) / static_cast<double>(tilts.size());
  }
  r.before_cv = before;
  r.after_cv = after;
}

LightingResult lighting_run(const FreeSpaceEvalOptions& o, const FloorModel& model, bool step, bool adapt) {
  const sim::Renderer renderer = make_renderer(o);
  FreeSpaceEvalOptions oo = o;
  oo.config.lighting.enabled = adapt;
  freespace::FreeSpaceStage stage(oo.config, model, o.intrinsics, o.head, "");
  LightingResult r;
  r.name = std::string(step ? "step 970 -> 570 lux" : "ramp 970 -> 570 lux") + (adapt ? ", adaptation on" : ", adaptation off");
  const int frames = 300, tenth = frames / 10;
  const sim::World w = sim::clear_floor_world(o.seed + 4242, 36);
  for (int i = 0; i < frames; ++i) {
    sim::RenderOptions ro;
    ro.lux = step ? (i < frames / 2 ? 970 : 570) : 970 - (970 - 570) * static_cast<double>(i) / (frames - 1);
    const sim::RenderedFrame f = renderer.render(w, ro, static_cast<std::uint64_t>(i) + 1);
    pipeline::FrameContext ctx = context_of(f, static_cast<std::uint64_t>(i));
    stage.process(ctx);
    const std::string& cells = ctx.out.free_space().cells();
    double free = 0, nsum = 0;
    int nk = 0;
    for (char c : cells) free += c == 1;
    for (float v : stage.last_match().normalised) {
      if (std::isfinite(v)) nsum += v, ++nk;
    }
    const double share = cells.empty() ? 0 : free / static_cast<double>(cells.size()), mean_n = nk ? nsum / nk : 0;
    if (i < tenth) r.start_free += share / tenth, r.start_n += mean_n / tenth;
    if (i >= frames - tenth) r.end_free += share / tenth, r.end_n += mean_n / tenth;
  }
  r.held = stage.figures().lighting_held;
  return r;
}

// The floor under a pixel, x left and y ahead of the camera's foot, by a camera model.
std::optional<cv::Point2d> floor_from_foot(const camera::CameraModel& cam, const camera::HeadGeometry& head, double tilt,
                                           cv::Point2d px) {
  const Eigen::Isometry3d r_T_c = head.camera_in_robot(0, tilt);
  const auto q = camera::pixel_to_plane(cam, r_T_c, {px.x, px.y});
  if (!q) return std::nullopt;
  return cv::Point2d(q->y() - r_T_c.translation().y(), q->x() - r_T_c.translation().x());
}

std::vector<ScreenToFloorRow> screen_to_floor_rows(const FreeSpaceEvalOptions& o) {
  const camera::CameraModel truth(o.intrinsics);
  camera::Intrinsics flat = o.intrinsics;
  flat.k1 = flat.k2 = 0;
  const camera::CameraModel undistorted(flat);
  const grid::CellGrid grid = make_grid(o);
  const double w = o.intrinsics.width_px, h = o.intrinsics.height_px;
  std::vector<ScreenToFloorRow> out;
  for (double tilt : {30.0, 40.0, 50.0}) {
    const auto bottom = floor_from_foot(truth, o.head, tilt, {w / 2, h}), top = floor_from_foot(truth, o.head, tilt, {w / 2, 0}),
               corner = floor_from_foot(truth, o.head, tilt, {0, 0});
    if (!bottom || !top || !corner) continue;
    const double height = o.head.camera_in_robot(0, tilt).translation().z();
    const freespace::ScreenToFloor paper(freespace::measured_distances(height, *bottom, *top, *corner), {static_cast<int>(w), static_cast<int>(h)});
    for (int r = 0; r < grid.rows(); ++r) {
      const double y = grid.cell(r, 0).y + grid.cell_size().height / 2.0;
      const cv::Point2d centre(w / 2, y), edge(grid.cell(r, 0).x + grid.cell_size().width / 2.0, y);
      const auto tc = floor_from_foot(truth, o.head, tilt, centre), te = floor_from_foot(truth, o.head, tilt, edge);
      const auto ue = floor_from_foot(undistorted, o.head, tilt, edge);
      if (!tc || !te || !ue) continue;
      ScreenToFloorRow row{tilt, r, tc->y};
      row.paper_centre_cm = cv::norm(*paper.floor_of(centre) - *tc);
      row.paper_edge_cm = cv::norm(*paper.floor_of(edge) - *te);
      row.pinhole_edge_cm = 0;  // the renderer's own model: the same numbers
      row.undistorted_edge_cm = cv::norm(*ue - *te);
      out.push_back(row);
    }
  }
  return out;
}

}  // namespace

void CellCounts::add(const CellCounts& o) {
  ff += o.ff, fo += o.fo, fu += o.fu, of += o.of, oo += o.oo, ou += o.ou;
  frames += o.frames, footprint_frames += o.footprint_frames, footprint_free_frames += o.footprint_free_frames;
  footprint_cells += o.footprint_cells, footprint_cells_free += o.footprint_cells_free;
  stage_ms += o.stage_ms;
  ball_frames += o.ball_frames, ball_found += o.ball_found, goal_frames += o.goal_frames, goal_found += o.goal_found;
  named_ball += o.named_ball, named_ball_right += o.named_ball_right, named_goal += o.named_goal;
  named_goal_right += o.named_goal_right;
  detector_ball_found += o.detector_ball_found, detector_goal_found += o.detector_goal_found;
  detector_false += o.detector_false;
  peaks += o.peaks, peaks_on_ball += o.peaks_on_ball, peaks_on_goal += o.peaks_on_goal;
  peaks_on_robot += o.peaks_on_robot, peaks_on_nothing += o.peaks_on_nothing;
}

FloorModel capture_sim_floor_model(const FreeSpaceEvalOptions& o, const Progress& progress) {
  return capture_model(o, false, progress);
}

FreeSpaceEvalResult run_free_space_eval(const FreeSpaceEvalOptions& o, const Progress& progress) {
  FreeSpaceEvalResult r;
  r.screen_to_floor = screen_to_floor_rows(o);
  const freespace::Reassurance named = sim_templates(o);
  std::vector<bool> light_kinds{false};
  if (o.uneven) light_kinds.push_back(true);
  std::uint64_t condition = 0;
  for (bool uneven : light_kinds) {
    FloorModel model;
    if (!o.model_path.empty()) {
      auto m = freespace::load_floor_model(o.model_path);
      if (!m) throw std::runtime_error(m.error().message);
      model = std::move(m).value();
    } else {
      model = capture_model(o, uneven, progress);
    }
    r.banks = model.banks.size();
    if (!uneven) normalisation(o, model, r);
    for (double lux : o.lux) {
      r.conditions.push_back(run_condition(o, model, named, lux, uneven, o.seed * 1000 + condition++));
      r.all.add(r.conditions.back().counts);
      if (progress) progress("scenes", static_cast<std::uint32_t>(r.conditions.size()),
                             static_cast<std::uint32_t>(o.lux.size() * light_kinds.size()));
    }
    if (!uneven) {
      for (bool step : {false, true}) {
        for (bool adapt : {true, false}) r.lighting.push_back(lighting_run(o, model, step, adapt));
      }
    }
  }
  return r;
}

}  // namespace percept::eval
