// The free-space stage's speed on 640x480 simulated frames, one core, side
// by side in one run, frame by frame interleaved: the whole stage (SAD,
// floor box and outliers of 56 cells, threshold, paint checks, lighting,
// eq. 4-5 and voting) on a video of a panning head, its one pass over the
// cells alone, and OpenCV doing
// only the SAD part per cell: cv::matchTemplate with TM_SQDIFF, and
// cv::absdiff + cv::sum. Prints microseconds per frame and the ratios; JSON
// with --json.
//   free_space_bench [--frames N (20)] [--reps N (50)] [--json FILE] [--stage-only (for a profiler)]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "freespace/floor_capture.hpp"
#include "freespace/free_space_stage.hpp"
#include "freespace/sad.hpp"
#include "render/renderer.hpp"
#include "world/world_generator.hpp"

using namespace percept;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kTilt = 36;

double us_since(Clock::time_point t0) { return std::chrono::duration<double, std::micro>(Clock::now() - t0).count(); }

struct Sides {
  double stage = 0, pass = 0, match_template = 0, absdiff_sum = 0;
};

// A bank captured at kTilt from ten clear-floor views.
Result<freespace::FloorModel> capture_model(const sim::Renderer& renderer, const grid::CellGrid& grid,
                                            const freespace::FreeSpaceConfig& config) {
  freespace::CaptureInput in;
  in.tilt_deg = kTilt;
  in.row_has_floor = freespace::rows_with_floor(renderer.camera(), camera::HeadGeometry{}, grid, 0, kTilt, config.max_range_cm);
  for (std::uint64_t i = 0; i < 10; ++i) in.images.push_back(renderer.render(sim::clear_floor_world(500 + i, kTilt), {}, i).image);
  auto bank = freespace::capture_bank(in, grid);
  if (!bank) return bank.error();
  return freespace::FloorModel{grid.rows(), grid.cols(), grid.image(), {std::move(bank).value()}};
}

// A video: one random scene, the head panning 0.5 degrees a frame, the world moving at 30 Hz.
std::vector<cv::Mat> video(const sim::Renderer& renderer, int frames) {
  std::vector<cv::Mat> images;
  sim::World w = sim::random_world(900);
  w.self.tilt_deg = kTilt;
  for (int i = 0; i < frames; ++i) {
    w.self.pan_deg = -10 + 0.5 * i;
    images.push_back(renderer.render(w, {}, static_cast<std::uint64_t>(i)).image);
    w.step(1.0 / 30);
  }
  return images;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 20, reps = 50;
  bool stage_only = false;  // the stage alone, for a profiler
  std::string json;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) frames = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc) reps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--json") && i + 1 < argc) json = argv[++i];
    else if (!std::strcmp(argv[i], "--stage-only")) stage_only = true;
    else {
      std::printf("free_space_bench [--frames N (20)] [--reps N (50)] [--json FILE] [--stage-only]\n"
                  "The free-space stage per 640x480 frame beside OpenCV's matchTemplate (TM_SQDIFF) and\n"
                  "absdiff + sum per cell, one thread (run it under taskset -c 0).\n");
      return std::strcmp(argv[i], "--help") ? 2 : 0;
    }
  }
  cv::setNumThreads(1);
  const sim::Renderer renderer(camera::Intrinsics{}, camera::HeadGeometry{}, sim::FieldSpec{});
  const grid::CellGrid grid(7, 8, {640, 480});
  freespace::FreeSpaceConfig config;
  const auto captured = capture_model(renderer, grid, config);
  if (!captured) {
    std::fprintf(stderr, "free_space_bench: %s\n", captured.error().message.c_str());
    return 1;
  }
  const freespace::FloorModel& model = captured.value();
  const freespace::FloorBank& b = model.banks.front();
  const std::vector<cv::Mat> images = video(renderer, frames);
  std::fprintf(stderr, "free_space_bench: %d frames x %d reps\n", frames, reps);
  freespace::FreeSpaceStage stage(config, model, camera::Intrinsics{}, camera::HeadGeometry{}, "");
  std::vector<cv::Mat> templ(static_cast<std::size_t>(grid.count()));
  std::vector<std::optional<cv::Vec3b>> paint(templ.size());
  for (int k = 0; k < grid.count(); ++k) {
    const int r = k / grid.cols(), c = k % grid.cols();
    if (!b.row_has_floor(r)) continue;
    templ[static_cast<std::size_t>(k)] = b.cell_template(r, c, 1.0);
    paint[static_cast<std::size_t>(k)] = b.cell_paint(r, c, 1.0);
  }
  Sides sum;
  double sink = 0;
  cv::Mat result, diff;
  for (int rep = 0; rep < reps; ++rep) {
    for (const cv::Mat& image : images) {
      pipeline::FrameContext ctx;
      ctx.camera.image = image;
      ctx.head = pipeline::HeadPoseDeg{0, kTilt};
      auto t0 = Clock::now();
      stage.process(ctx);
      sum.stage += us_since(t0);
      if (stage_only) continue;
      t0 = Clock::now();
      for (int k = 0; k < grid.count(); ++k) {
        if (templ[static_cast<std::size_t>(k)].empty()) continue;
        const auto s = freespace::cell_sums(image(grid.cell(k / grid.cols(), k % grid.cols())), templ[static_cast<std::size_t>(k)],
                                            paint[static_cast<std::size_t>(k)], 20, b.row_step);
        sink += static_cast<double>(s.sad);
      }
      sum.pass += us_since(t0);
      t0 = Clock::now();
      for (int k = 0; k < grid.count(); ++k) {
        if (templ[static_cast<std::size_t>(k)].empty()) continue;
        cv::matchTemplate(image(grid.cell(k / grid.cols(), k % grid.cols())), templ[static_cast<std::size_t>(k)], result, cv::TM_SQDIFF);
        sink += result.at<float>(0, 0);
      }
      sum.match_template += us_since(t0);
      t0 = Clock::now();
      for (int k = 0; k < grid.count(); ++k) {
        if (templ[static_cast<std::size_t>(k)].empty()) continue;
        cv::absdiff(image(grid.cell(k / grid.cols(), k % grid.cols())), templ[static_cast<std::size_t>(k)], diff);
        sink += cv::sum(diff)[0];
      }
      sum.absdiff_sum += us_since(t0);
    }
  }
  const double n = static_cast<double>(frames) * reps;
  const auto fig = stage.figures();
  std::fprintf(stderr, "free_space_bench: %.2f paint checks and %.2f template builds a frame, %llu relocks\n",
               static_cast<double>(fig.paint_checks) / n, static_cast<double>(stage.last_match().template_builds) / n,
               static_cast<unsigned long long>(fig.relocks));
  const Sides per{sum.stage / n, sum.pass / n, sum.match_template / n, sum.absdiff_sum / n};
  std::printf("free space, 640x480, %d cells, %d frames x %d reps, one thread (checksum %.0f)\n\n", grid.count(), frames,
              reps, sink > 0 ? 1.0 : 0.0);
  std::printf("| side | us per frame | vs whole stage |\n|---|---|---|\n");
  std::printf("| whole stage (ours) | %.1f | 1.00 |\n", per.stage);
  std::printf("| its pass over the cells (SAD, floor box, outliers, intensity; every %d. row) | %.1f | %.2f |\n", b.row_step,
              per.pass, per.pass / per.stage);
  std::printf("| cv::matchTemplate TM_SQDIFF per cell | %.1f | %.2f |\n", per.match_template, per.match_template / per.stage);
  std::printf("| cv::absdiff + cv::sum per cell | %.1f | %.2f |\n", per.absdiff_sum, per.absdiff_sum / per.stage);
  if (!json.empty()) {
    std::ofstream(json) << "{\"frames\": " << frames << ", \"reps\": " << reps << ", \"cells\": " << grid.count()
                        << ", \"stage_us\": " << per.stage << ", \"pass_us\": " << per.pass
                        << ", \"match_template_us\": " << per.match_template << ", \"absdiff_sum_us\": " << per.absdiff_sum
                        << ", \"match_template_over_stage\": " << per.match_template / per.stage
                        << ", \"absdiff_sum_over_stage\": " << per.absdiff_sum / per.stage << "}\n";
  }
  return 0;
}
