#pragma once
// Settings every percept-sim command shares: the camera, the head, the
// field, the renderer and the IR mounts.

#include <string>

#include "camera/camera_model.hpp"
#include "camera/head_geometry.hpp"
#include "cell_grid/cell_grid.hpp"
#include "render/renderer.hpp"
#include "settings/registry.hpp"

namespace percept::sim {

struct SimSettings {
  camera::Intrinsics camera;
  std::uint32_t width_px = 640, height_px = 480;
  camera::HeadGeometry head;
  FieldSpec field;
  RenderOptions render;
  IrSensorsSpec ir;
  std::uint32_t free_space_rows = 7, free_space_cols = 8;  // the grid of the free-space truth
  std::uint32_t threads = 2;
  std::uint32_t seed = 1;

  void register_all(settings::Registry& r);
  // The camera at the configured image size.
  camera::Intrinsics intrinsics() const { return camera.resized(static_cast<int>(width_px), static_cast<int>(height_px)); }
  Renderer renderer() const;
  grid::CellGrid free_space_grid() const;
};

}  // namespace percept::sim
