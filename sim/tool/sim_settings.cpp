#include "tool/sim_settings.hpp"

namespace percept::sim {

void SimSettings::register_all(settings::Registry& r) {
  r.add("image.width_px", &width_px, "rendered image width (the lens scales with it)");
  r.add("image.height_px", &height_px, "rendered image height");
  camera.register_all(r, "camera.");
  head.register_all(r, "head.");
  field.register_all(r, "field.");
  render.register_all(r, "render.");
  ir.register_all(r, "ir_mount.");
  r.add("truth.free_space_rows", &free_space_rows, "rows of the grid the free-space truth is given on");
  r.add("truth.free_space_cols", &free_space_cols, "columns of the grid the free-space truth is given on");
  r.add("threads", &threads, "rendering threads (dataset and calibration-map images rendered at once)");
  r.add("seed", &seed, "seed of everything random");
}

Renderer SimSettings::renderer() const {
  Renderer r(intrinsics(), head, field, seed);
  r.ir = ir;
  return r;
}

grid::CellGrid SimSettings::free_space_grid() const {
  return grid::CellGrid(static_cast<int>(free_space_rows), static_cast<int>(free_space_cols),
                        {static_cast<int>(width_px), static_cast<int>(height_px)});
}

}  // namespace percept::sim
