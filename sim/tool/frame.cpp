// percept-sim frame: one image of the demo world (or of the random world of
// --seed) at the first --lux level, with its ground truth on stdout.
#include <cstdio>
#include <iostream>

#include <opencv2/imgcodecs.hpp>

#include "tool/commands.hpp"
#include "tool/truth_writer.hpp"
#include "world/world_generator.hpp"

namespace percept::sim {

int run_frame(const SimSettings& s, const CommandOptions& o) {
  const World w = o.random ? random_world(s.seed, {}, s.field) : demo_world(s.field);
  RenderOptions opt = s.render;
  opt.lux = o.lux.front();
  opt.threads = static_cast<int>(s.threads);
  const RenderedFrame f = s.renderer().render(w, opt, s.seed);
  if (!cv::imwrite(o.out, f.image)) {
    std::fprintf(stderr, "percept-sim: cannot write %s\n", o.out.c_str());
    return 1;
  }
  std::cout << manifest_line(o.out, opt.lux, s.seed, w, f) << "\n";
  return 0;
}

}  // namespace percept::sim
