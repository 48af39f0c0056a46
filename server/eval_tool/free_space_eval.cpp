#include "eval_tool/free_space_eval.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "freespace/floor_capture.hpp"
#include "freespace/free_space_stage.hpp"
#include "render/floor_truth.hpp"
#include "render/renderer.hpp"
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

ConditionResult run_condition(const FreeSpaceEvalOptions& o, const FloorModel& model, double lux, bool uneven,
                              std::uint64_t seed) {
  const sim::Renderer renderer = make_renderer(o);
  const grid::CellGrid grid = make_grid(o);
  freespace::FreeSpaceStage stage(o.config, model, o.intrinsics, o.head, "");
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
    if (std::getenv("FS_CELLS")) {
      const auto& m = stage.last_match();
      const std::string& cells = ctx.out.free_space().cells();
      for (std::size_t k = 0; k < cells.size(); ++k) {
        std::fprintf(stderr, "CELL %d %zu %d %.3f %d %.3f %.4f %.1f %.4f\n", i, k, cells[k], truth.clear[k], truth.footprint[k],
                     m.normalised[k], m.outliers[k], f.tilt_deg, m.carpet_outliers[k]);
      }
    }
  }
  return r;
}

// Fig. 3b-c: how much the cells' values vary over clear floor, before and after E.
void normalisation(const FreeSpaceEvalOptions& o, const FloorModel& model, FreeSpaceEvalResult& r) {
  const sim::Renderer renderer = make_renderer(o);
  freespace::FreeSpaceStage stage(o.config, model, o.intrinsics, o.head, "");
  double before = 0, after = 0;
  int n = 0;
  for (std::uint32_t i = 0; i < 24; ++i) {
    const std::uint64_t s = sim::dataset_image_seed(o.seed + 7777, i);
    const double tilt = o.capture_tilts[i % o.capture_tilts.size()];
    sim::RenderOptions ro;
    ro.lux = o.capture_lux;
    const sim::RenderedFrame f = renderer.render(sim::clear_floor_world(s, tilt), ro, s);
    pipeline::FrameContext ctx = context_of(f, i);
    stage.reset();
    stage.process(ctx);
    const auto cv_of = [](const std::vector<float>& v) {
      double sum = 0, sum2 = 0;
      int k = 0;
      for (float x : v) {
        if (!std::isfinite(x)) continue;
        sum += x;
        sum2 += static_cast<double>(x) * x;
        ++k;
      }
      if (k < 2 || sum <= 0) return 0.0;
      const double mean = sum / k;
      return std::sqrt(std::max(0.0, sum2 / k - mean * mean)) / mean;
    };
    before += cv_of(stage.last_match().sad);
    after += cv_of(stage.last_match().normalised);
    ++n;
  }
  r.before_cv = before / n;
  r.after_cv = after / n;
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
    if (i == 0 && std::getenv("FS_DEBUG")) {
      const auto& m = stage.last_match();
      const freespace::FloorBank* b = model.bank_for(36, 3);
      for (int k = 0; k < 56; ++k) std::fprintf(stderr, "%s%7.0f/%7.0f", k % 8 ? " " : "\n", m.sad[k], b->expected_sad.at<float>(k / 8, k % 8));
      std::fprintf(stderr, "\ngain %f spread %f paint %f %f %f\n", m.gain, b->spread, b->paint[0], b->paint[1], b->paint[2]);
      for (int k = 0; k < 56; ++k) std::fprintf(stderr, "%s%5.3f/%3.0f", k % 8 ? " " : "\n", m.outliers[k], b->cut.at<float>(k / 8, k % 8));
    }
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

}  // namespace

void CellCounts::add(const CellCounts& o) {
  ff += o.ff, fo += o.fo, fu += o.fu, of += o.of, oo += o.oo, ou += o.ou;
  frames += o.frames, footprint_frames += o.footprint_frames, footprint_free_frames += o.footprint_free_frames;
  footprint_cells += o.footprint_cells, footprint_cells_free += o.footprint_cells_free;
  stage_ms += o.stage_ms;
}

FloorModel capture_sim_floor_model(const FreeSpaceEvalOptions& o, const Progress& progress) {
  return capture_model(o, false, progress);
}

FreeSpaceEvalResult run_free_space_eval(const FreeSpaceEvalOptions& o, const Progress& progress) {
  FreeSpaceEvalResult r;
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
      r.conditions.push_back(run_condition(o, model, lux, uneven, o.seed * 1000 + condition++));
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
