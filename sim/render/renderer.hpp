#pragma once
// Renderer: what the robot's camera sees, and the ground truth of it.
// A ray per pixel (through the lens model, on the head's actual pan and
// tilt) meets the floor texture, the walls, the goals, the objects and the
// room beyond; surfaces are lit from overhead (optionally unevenly) with
// contact shadows and a highlight on the ball; then the camera: exposure,
// gain and colour balance from the illumination in lux, motion blur,
// vignetting, sensor noise, gamma, optional JPEG.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "camera/camera_model.hpp"
#include "camera/head_geometry.hpp"
#include "render/floor_texture.hpp"
#include "settings/registry.hpp"
#include "world/ir_sensors.hpp"
#include "world/world.hpp"

namespace percept::sim {

struct RenderOptions {
  double lux = 780;              // illumination on the field
  bool uneven_lighting = false;  // brighter under the lamps, darker between
  bool noise = true;
  bool vignetting = true;
  bool motion_blur = true;
  double exposure_ms = 8;        // for motion blur
  std::uint32_t jpeg_quality = 0;  // 1..100: pass the image through JPEG; 0: off
  int threads = 1;               // rows rendered in parallel; 1 for one core

  void register_all(settings::Registry& registry, const std::string& prefix);
};

struct ObjectTruth {
  int object;  // index in Scene::objects
  Kind kind;
  Team team;
  int id;
  cv::Rect box;                  // visible pixels
  cv::Point2d centroid;          // of the visible pixels
  int visible_pixels = 0;
  int marker_pixels = 0;         // robots: of those, the pixels that show the team marker on top
  double visible_fraction = 0;   // of the object's image, counting occlusion and the border
  double bearing_deg = 0;        // from our robot's mass centre, on the floor
  double range_cm = 0;
  std::optional<cv::Point2d> centre_px;  // the object's centre through the camera model
};

struct RenderedFrame {
  cv::Mat image;  // CV_8UC3, BGR
  cv::Mat ids;    // CV_16S, object index per pixel or -1
  cv::Mat marker; // CV_8U, 1 where a robot's team marker shows, else 0
  cv::Mat floor;  // CV_8U, 1 where the carpet inside the walls shows (lines included), else 0
  std::vector<ObjectTruth> objects;  // every ground-truth object with at least one visible pixel
  double pan_deg = 0, tilt_deg = 0;
  std::array<double, 5> ir_cm{};
};

class Renderer {
 public:
  Renderer(const camera::Intrinsics& intrinsics, const camera::HeadGeometry& head, const FieldSpec& field,
           std::uint64_t texture_seed = 7);

  // `seed` drives the sensor noise of this frame.
  RenderedFrame render(const World& world, const RenderOptions& options, std::uint64_t seed) const;

  const camera::CameraModel& camera() const { return camera_; }
  const camera::HeadGeometry& head() const { return head_; }
  // Camera pose in the world for our robot's pose and head.
  Eigen::Isometry3d camera_in_world(const World& world) const;

  IrSensorsSpec ir;

 private:
  void shade_rows(int r0, int r1, const World& world, const Scene& scene, const Eigen::Isometry3d& w_T_c,
                  const RenderOptions& opt, cv::Mat& radiance, RenderedFrame& out) const;

  camera::CameraModel camera_;
  camera::HeadGeometry head_;
  FloorTexture floor_;
  std::vector<cv::Vec3f> rays_;  // camera-frame unit ray per pixel, row-major
  cv::Mat vignette_;             // CV_32F gain per pixel
  double frustum_tan_x_ = 0, frustum_tan_y_ = 0;
};

}  // namespace percept::sim
