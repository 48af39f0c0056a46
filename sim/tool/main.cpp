// percept-sim (first cut): renders one frame of the demo world.
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include "render/renderer.hpp"
#include "world/world_generator.hpp"
int main(int argc, char** argv) {
  using namespace percept::sim;
  World w = argc > 3 ? random_world(std::stoull(argv[3])) : demo_world();
  Renderer r({}, {}, w.field);
  RenderOptions o;
  o.lux = argc > 2 ? std::stod(argv[2]) : 780;
  auto f = r.render(w, o, 1);
  cv::imwrite(argc > 1 ? argv[1] : "frame.png", f.image);
  for (const auto& t : f.objects) std::cout << int(t.kind) << " box " << t.box << " vis " << t.visible_fraction << " bearing " << t.bearing_deg << " range " << t.range_cm << "\n";
}
