// percept-sim video: a scenario rendered frame by frame, as an image
// sequence (OUT/frame_000000.png ...) or a video file when OUT ends in .avi
// (Motion-JPEG), with truth.jsonl beside it.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "tool/commands.hpp"
#include "tool/truth_writer.hpp"
#include "world/scenario.hpp"

namespace percept::sim {

namespace fs = std::filesystem;

int run_video(const SimSettings& s, const CommandOptions& o) {
  Scenario sc = o.scenario.empty() ? Scenario::demo() : Scenario::load(o.scenario);
  sc.world.field = s.field;
  const double duration = o.duration_s > 0 ? o.duration_s : sc.duration_s;
  const bool avi = fs::path(o.out).extension() == ".avi";
  const fs::path dir = avi ? fs::path(o.out).parent_path() : fs::path(o.out);
  if (!dir.empty()) fs::create_directories(dir);
  const Renderer renderer = s.renderer();
  cv::VideoWriter writer;
  if (avi) {
    writer.open(o.out, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), o.fps,
                cv::Size(static_cast<int>(s.width_px), static_cast<int>(s.height_px)));
    if (!writer.isOpened()) {
      std::fprintf(stderr, "percept-sim: cannot write %s\n", o.out.c_str());
      return 1;
    }
  }
  std::ofstream truth(avi ? fs::path(o.out).replace_extension(".jsonl") : dir / "truth.jsonl");
  RenderOptions opt = s.render;
  opt.lux = sc.lux.value_or(opt.lux);
  opt.threads = static_cast<int>(s.threads);
  const int frames = static_cast<int>(duration * o.fps);
  for (int i = 0; i < frames; ++i) {
    const auto [pan, tilt] = sc.head_at(sc.world.time_s);
    sc.world.self.pan_deg = pan;
    sc.world.self.tilt_deg = tilt;
    const RenderedFrame f = renderer.render(sc.world, opt, static_cast<std::uint64_t>(s.seed) * 104729 + static_cast<std::uint64_t>(i));
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", i);
    if (avi) {
      writer.write(f.image);
    } else {
      cv::imwrite((dir / name).string(), f.image);
    }
    truth << manifest_line(avi ? std::to_string(i) : name, opt.lux, static_cast<std::uint64_t>(i), sc.world, f) << "\n";
    sc.world.step(1.0 / o.fps);
    if (i % 10 == 0 || i + 1 == frames) std::fprintf(stderr, "\rvideo: %d/%d frames", i + 1, frames);
  }
  std::fprintf(stderr, "\nvideo: %d frames to %s\n", frames, o.out.c_str());
  return 0;
}

}  // namespace percept::sim
