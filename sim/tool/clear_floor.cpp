// percept-sim clear-floor: images of clear floor (no ball, robot or obstacle
// in view) at each head tilt, for capturing the free-space floor model; or,
// with --sequence ramp|step, one view whose light changes frame by frame
// from the first --lux level to the last (slowly, or in one step halfway).
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "tool/commands.hpp"
#include "tool/truth_writer.hpp"
#include "world/world_generator.hpp"

namespace percept::sim {
namespace {

namespace fs = std::filesystem;

double lux_at(const CommandOptions& o, std::uint32_t i) {
  if (o.sequence.empty()) return o.lux[i % o.lux.size()];
  const double a = o.lux.front(), b = o.lux.back();
  if (o.sequence == "step") return i < o.count / 2 ? a : b;
  return o.count > 1 ? a + (b - a) * i / (o.count - 1) : a;
}

}  // namespace

int run_clear_floor(const SimSettings& s, const CommandOptions& o) {
  if (!o.sequence.empty() && o.sequence != "ramp" && o.sequence != "step") {
    throw std::invalid_argument("--sequence must be ramp or step");
  }
  const fs::path root(o.out);
  fs::create_directories(root / "images");
  const Renderer renderer = s.renderer();
  const grid::CellGrid cells = s.free_space_grid();
  std::ofstream manifest(root / "manifest.jsonl");
  std::uint32_t n = 0;
  for (std::size_t t = 0; t < o.tilts.size(); ++t) {
    for (std::uint32_t i = 0; i < o.count; ++i, ++n) {
      const std::uint64_t seed = dataset_image_seed(s.seed, o.sequence.empty() ? n : static_cast<std::uint32_t>(t));
      const World w = clear_floor_world(seed, o.tilts[t], s.field);
      RenderOptions opt = s.render;
      opt.lux = lux_at(o, i);
      opt.threads = static_cast<int>(std::max<std::uint32_t>(1, s.threads));
      const RenderedFrame f = renderer.render(w, opt, dataset_image_seed(s.seed + 1, n));
      char name[40];
      std::snprintf(name, sizeof name, "floor_%06u.png", n);
      cv::imwrite((root / "images" / name).string(), f.image);
      const FloorCellTruth floor = floor_cell_truth(renderer, w, f, cells);
      manifest << manifest_line(std::string("images/") + name, opt.lux, seed, w, f, &floor) << "\n";
      std::fprintf(stderr, "\rclear-floor: %u/%zu images", n + 1, o.tilts.size() * o.count);
    }
  }
  std::fprintf(stderr, "\nclear-floor: %u images in %s\n", n, root.c_str());
  return 0;
}

}  // namespace percept::sim
