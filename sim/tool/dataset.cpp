// percept-sim dataset: seeded random scenes at chosen lux levels, as PASCAL
// VOC (JPEGImages/, Annotations/, ImageSets/Main/all.txt) plus manifest.jsonl.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tool/commands.hpp"
#include "tool/truth_writer.hpp"
#include "world/world_generator.hpp"

namespace percept::sim {

namespace fs = std::filesystem;

int run_dataset(const SimSettings& s, const CommandOptions& o) {
  const fs::path root(o.out);
  fs::create_directories(root / "JPEGImages");
  fs::create_directories(root / "Annotations");
  fs::create_directories(root / "ImageSets" / "Main");
  const Renderer renderer = s.renderer();
  const grid::CellGrid cells = s.free_space_grid();
  std::ofstream manifest(root / "manifest.jsonl"), list(root / "ImageSets" / "Main" / "all.txt");
  const std::uint32_t batch = std::max<std::uint32_t>(1, s.threads) * 4;
  std::vector<std::string> lines(batch), names(batch);
  for (std::uint32_t start = 0; start < o.count; start += batch) {
    const std::uint32_t n = std::min(batch, o.count - start);
    cv::parallel_for_(cv::Range(0, static_cast<int>(n)), [&](const cv::Range& r) {
      for (int k = r.start; k < r.end; ++k) {
        const std::uint32_t i = start + static_cast<std::uint32_t>(k);
        const std::uint64_t seed = dataset_image_seed(s.seed, i);
        RandomWorldOptions world_options;
        world_options.goal_view_probability = o.goal_views;
        const World w = random_world(seed, world_options, s.field);
        RenderOptions opt = s.render;
        opt.lux = o.lux[i % o.lux.size()];
        opt.threads = 1;
        const RenderedFrame f = renderer.render(w, opt, seed);
        char name[32];
        std::snprintf(name, sizeof name, "sim_%06u", i);
        names[static_cast<std::size_t>(k)] = name;
        cv::imwrite((root / "JPEGImages" / (std::string(name) + ".png")).string(), f.image);
        std::ofstream(root / "Annotations" / (std::string(name) + ".xml")) << voc_xml("JPEGImages", std::string(name) + ".png", f);
        const FloorCellTruth floor = floor_cell_truth(renderer, w, f, cells);
        lines[static_cast<std::size_t>(k)] =
            manifest_line(std::string("JPEGImages/") + name + ".png", opt.lux, seed, w, f, &floor);
      }
    }, static_cast<int>(std::max<std::uint32_t>(1, s.threads)));
    for (std::uint32_t k = 0; k < n; ++k) {
      manifest << lines[k] << "\n";
      list << names[k] << "\n";
    }
    std::fprintf(stderr, "\rdataset: %u/%u images", start + n, o.count);
  }
  std::fprintf(stderr, "\ndataset: %u images in %s\n", o.count, root.c_str());
  return 0;
}

}  // namespace percept::sim
