#include "render/renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <opencv2/core/utility.hpp>

#include "render/camera_pipeline.hpp"

namespace percept::sim {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

cv::Vec3f bgr(const Rgb& c) { return {c.b, c.g, c.r}; }

std::optional<Hit> intersect(const Body& b, const Ray& r) {
  return std::visit([&](const auto& s) { return s.intersect(r); }, b.shape);
}

// The pixels a body can cover: its bounding box's corners through the lens,
// or the whole image when a corner is behind the camera or too far off-axis
// for the distortion polynomial to be monotonic.
cv::Rect screen_box(const Body& b, const camera::CameraModel& cam, const Eigen::Isometry3d& c_T_w, double tan_x,
                    double tan_y) {
  const auto& k = cam.intrinsics();
  const cv::Rect all(0, 0, k.width_px, k.height_px);
  Eigen::Vector3d lo, hi;
  body_bounds(b, lo, hi);
  // Outside the view frustum (all corners beyond one of its side planes):
  // no pixels at all.
  std::array<int, 4> outside{};
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d q = c_T_w * Eigen::Vector3d(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
    outside[0] += q.x() > tan_x * q.z();
    outside[1] += -q.x() > tan_x * q.z();
    outside[2] += q.y() > tan_y * q.z();
    outside[3] += -q.y() > tan_y * q.z();
  }
  for (int n : outside) {
    if (n == 8) return {};
  }
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  const double r2_max = k.k1 < 0 ? 1.0 / (3.0 * -k.k1) : 4.0;
  // Corners and points along the 12 edges: barrel distortion bows straight
  // edges outward past the corners.
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  for (std::size_t i = 0; i < 8; ++i) {
    for (std::size_t j = i + 1; j < 8; ++j) {
      const std::size_t diff = i ^ j;
      if (diff != 1 && diff != 2 && diff != 4) continue;  // an edge
      for (int s = 1; s < 8; ++s) pts.push_back(pts[i] + (pts[j] - pts[i]) * (s / 8.0));
    }
  }
  for (const auto& p : pts) {
    const Eigen::Vector3d q = c_T_w * p;
    if (q.z() <= 1e-3) return all;
    const double r2 = (q.x() * q.x() + q.y() * q.y()) / (q.z() * q.z());
    if (r2 > r2_max) return all;
    const auto px = cam.project(q);
    x0 = std::min(x0, px->x());
    y0 = std::min(y0, px->y());
    x1 = std::max(x1, px->x());
    y1 = std::max(y1, px->y());
  }
  const cv::Rect box(cv::Point(static_cast<int>(std::floor(x0)) - 2, static_cast<int>(std::floor(y0)) - 2),
                     cv::Point(static_cast<int>(std::ceil(x1)) + 3, static_cast<int>(std::ceil(y1)) + 3));
  return box & all;
}

// Overhead light: towards the lamps, and how much of it reaches (x, y).
const Eigen::Vector3d kToLight = Eigen::Vector3d(0.3, 0.2, 1.0).normalized();

float light_at(double x, double y, bool uneven) {
  if (!uneven) return 1.0f;
  double best = 0;
  for (double lx : {-110.0, 110.0}) {
    for (double ly : {-80.0, 80.0}) {
      best = std::max(best, std::exp(-((x - lx) * (x - lx) + (y - ly) * (y - ly)) / (2 * 110.0 * 110.0)));
    }
  }
  return static_cast<float>(0.6 + 0.75 * best);
}

struct Caster {
  double x, y, r;
};

}  // namespace

void RenderOptions::register_all(settings::Registry& r, const std::string& p) {
  r.add(p + "lux", &lux, "illumination on the field in lux (the paper tests 570..970)");
  r.add(p + "uneven_lighting", &uneven_lighting, "brighter under four lamps, darker between them");
  r.add(p + "noise", &noise, "sensor noise");
  r.add(p + "vignetting", &vignetting, "darker image corners");
  r.add(p + "motion_blur", &motion_blur, "blur moving objects over the exposure time");
  r.add(p + "exposure_ms", &exposure_ms, "exposure time, for motion blur");
  r.add(p + "jpeg_quality", &jpeg_quality, "pass each image through JPEG at this quality (1..100); 0: off");
}

Renderer::Renderer(const camera::Intrinsics& intrinsics, const camera::HeadGeometry& head, const FieldSpec& field,
                   std::uint64_t texture_seed)
    : camera_(intrinsics), head_(head), floor_(field, texture_seed) {
  const int w = intrinsics.width_px, h = intrinsics.height_px;
  rays_.resize(static_cast<std::size_t>(w) * h);
  vignette_.create(h, w, CV_32F);
  const double rmax2 = (w * w + h * h) / 4.0;
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const Eigen::Vector3d d = camera_.ray({static_cast<double>(c), static_cast<double>(r)});
      rays_[static_cast<std::size_t>(r) * w + c] = cv::Vec3f(static_cast<float>(d.x()), static_cast<float>(d.y()),
                                                             static_cast<float>(d.z()));
      const double rr = ((c - intrinsics.cx_px) * (c - intrinsics.cx_px) +
                         (r - intrinsics.cy_px) * (r - intrinsics.cy_px)) / rmax2;
      vignette_.at<float>(r, c) = static_cast<float>(1.0 - 0.28 * rr);
      if (r == 0 || c == 0 || r == h - 1 || c == w - 1) {  // the frustum, a little wider than the border rays
        frustum_tan_x_ = std::max(frustum_tan_x_, 1.02 * std::fabs(d.x() / d.z()));
        frustum_tan_y_ = std::max(frustum_tan_y_, 1.02 * std::fabs(d.y() / d.z()));
      }
    }
  }
}

Eigen::Isometry3d Renderer::camera_in_world(const World& world) const {
  const Pose& p = world.self.pose;
  Eigen::Isometry3d w_T_r = Eigen::Isometry3d::Identity();
  w_T_r.linear() = Eigen::AngleAxisd(p.heading_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  w_T_r.translation() = Eigen::Vector3d(p.x_cm, p.y_cm, 0);
  return w_T_r * head_.camera_in_robot(world.self.pan_deg, world.self.tilt_deg);
}

void Renderer::shade_rows(int r0, int r1, const World& world, const Scene& scene, const Eigen::Isometry3d& w_T_c,
                          const RenderOptions& opt, cv::Mat& radiance, RenderedFrame& frame) const {
  const int w = camera_.intrinsics().width_px;
  const Eigen::Matrix3f R = w_T_c.linear().cast<float>();
  const Eigen::Vector3d o = w_T_c.translation();
  const Eigen::Isometry3d c_T_w = w_T_c.inverse();

  // The walls are handled analytically below (they enclose the camera);
  // every other body is tested only within its screen box.
  std::vector<cv::Rect> boxes;
  boxes.reserve(scene.bodies.size());
  for (const auto& b : scene.bodies) {
    boxes.push_back(b.boundary ? cv::Rect() : screen_box(b, camera_, c_T_w, frustum_tan_x_, frustum_tan_y_));
  }
  std::vector<Caster> casters;
  for (const auto& b : scene.bodies) {
    if (b.object < 0) continue;
    if (const auto* s = std::get_if<Sphere>(&b.shape)) casters.push_back({s->centre.x(), s->centre.y(), s->radius});
    if (const auto* c = std::get_if<Cylinder>(&b.shape)) casters.push_back({c->axis_xy.x(), c->axis_xy.y(), c->radius});
  }
  const FieldSpec& f = world.field;
  const double room_x = f.length_cm / 2 + f.border_cm + 250, room_y = f.width_cm / 2 + f.border_cm + 250;
  std::vector<int> row_bodies;

  for (int r = r0; r < r1; ++r) {
    row_bodies.clear();
    for (int i = 0; i < static_cast<int>(boxes.size()); ++i) {
      if (r >= boxes[i].y && r < boxes[i].y + boxes[i].height) row_bodies.push_back(i);
    }
    auto* out = radiance.ptr<cv::Vec3f>(r);
    auto* id = frame.ids.ptr<std::int16_t>(r);
    auto* on_marker = frame.marker.ptr<std::uint8_t>(r);
    auto* on_floor = frame.floor.ptr<std::uint8_t>(r);
    const cv::Vec3f* ray = &rays_[static_cast<std::size_t>(r) * w];
    for (int c = 0; c < w; ++c) {
      const Eigen::Vector3f dc(ray[c][0], ray[c][1], ray[c][2]);
      const Eigen::Vector3d d = (R * dc).cast<double>();
      const Ray world_ray{o, d};
      double best = kInf;
      int body = -1;
      Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
      // Where the ray leaves the walled rectangle: the wall if low enough,
      // else the room beyond.
      const double X = f.length_cm / 2 + f.border_cm, Y = f.width_cm / 2 + f.border_cm;
      const double tx = d.x() > 0 ? (X - o.x()) / d.x() : d.x() < 0 ? (-X - o.x()) / d.x() : kInf;
      const double ty = d.y() > 0 ? (Y - o.y()) / d.y() : d.y() < 0 ? (-Y - o.y()) / d.y() : kInf;
      const double t_exit = std::min(tx, ty);
      bool on_wall = false;
      if (d.z() < 0) best = -o.z() / d.z();  // the floor
      if (t_exit < best && o.z() + t_exit * d.z() < f.wall_height_cm) {
        best = t_exit;
        on_wall = true;
        normal = tx < ty ? Eigen::Vector3d(d.x() > 0 ? -1 : 1, 0, 0) : Eigen::Vector3d(0, d.y() > 0 ? -1 : 1, 0);
      }
      for (int i : row_bodies) {
        const cv::Rect& b = boxes[static_cast<std::size_t>(i)];
        if (c < b.x || c >= b.x + b.width) continue;
        const auto hit = intersect(scene.bodies[static_cast<std::size_t>(i)], world_ray);
        if (hit && hit->t < best) {
          best = hit->t;
          body = i;
          normal = hit->normal;
          on_wall = false;
        }
      }
      cv::Vec3f col;
      id[c] = -1;
      on_marker[c] = 0;
      on_floor[c] = 0;
      if (body >= 0) {
        const Body& b = scene.bodies[static_cast<std::size_t>(body)];
        const Eigen::Vector3d p = o + best * d;
        col = bgr(b.colour);
        if (b.top_marker_radius > 0 && normal.z() > 0.9) {
          const auto& cyl = std::get<Cylinder>(b.shape);
          if ((Eigen::Vector2d(p.x(), p.y()) - cyl.axis_xy).norm() < b.top_marker_radius) {
            col = bgr(b.top_colour);
            on_marker[c] = 1;
          }
        }
        const double diffuse = std::max(0.0, normal.dot(kToLight));
        col *= static_cast<float>((0.45 + 0.55 * diffuse) * light_at(p.x(), p.y(), opt.uneven_lighting));
        if (b.specular > 0) {
          const Eigen::Vector3d refl = 2 * normal.dot(kToLight) * normal - kToLight;
          const double s = std::pow(std::max(0.0, refl.dot(-d)), 40.0) * b.specular;
          col += cv::Vec3f(1, 1, 1) * static_cast<float>(s);
        }
        id[c] = static_cast<std::int16_t>(b.object);
      } else if (on_wall) {
        const Eigen::Vector3d p = o + best * d;
        const double diffuse = std::max(0.0, normal.dot(kToLight));
        col = cv::Vec3f(0.70f, 0.72f, 0.72f) * static_cast<float>((0.45 + 0.55 * diffuse) * light_at(p.x(), p.y(), opt.uneven_lighting));
      } else if (best < kInf && std::fabs(o.x() + best * d.x()) < room_x && std::fabs(o.y() + best * d.y()) < room_y) {
        const Eigen::Vector3d p = o + best * d;
        col = floor_.at(p.x(), p.y());
        on_floor[c] = std::fabs(p.x()) < X && std::fabs(p.y()) < Y;
        float shade = 1.0f;
        for (const auto& k : casters) {
          const double dx = p.x() - k.x, dy = p.y() - k.y;
          const double dd = (dx * dx + dy * dy) / (1.69 * k.r * k.r);
          if (dd < 4) shade *= static_cast<float>(1.0 - 0.55 * std::exp(-dd * dd));
        }
        col *= static_cast<float>(0.93 * shade * light_at(p.x(), p.y(), opt.uneven_lighting));
      } else {
        // The room beyond the walls: panelled walls, a darker ceiling.
        const double rx = d.x() > 0 ? (room_x - o.x()) / d.x() : (-room_x - o.x()) / d.x();
        const double ry = d.y() > 0 ? (room_y - o.y()) / d.y() : (-room_y - o.y()) / d.y();
        const double t = std::min(rx, ry);
        const Eigen::Vector3d p = o + t * d;
        const double along = rx < ry ? p.y() : p.x();
        const float panel = (static_cast<int>(std::floor(along / 60.0)) & 1) ? 0.95f : 1.05f;
        col = p.z() > 220 ? cv::Vec3f(0.25f, 0.25f, 0.27f) : cv::Vec3f(0.50f, 0.55f, 0.58f) * panel;
        if (p.z() < 8) col = cv::Vec3f(0.2f, 0.2f, 0.2f);  // skirting
      }
      out[c] = col;
    }
  }
}

RenderedFrame Renderer::render(const World& world, const RenderOptions& opt, std::uint64_t seed) const {
  const auto& k = camera_.intrinsics();
  const Scene scene = world.scene();
  const Eigen::Isometry3d w_T_c = camera_in_world(world);
  cv::Mat radiance(k.height_px, k.width_px, CV_32FC3);
  RenderedFrame out;
  out.ids.create(k.height_px, k.width_px, CV_16S);
  out.marker.create(k.height_px, k.width_px, CV_8U);
  out.floor.create(k.height_px, k.width_px, CV_8U);
  if (opt.threads > 1) {
    cv::parallel_for_(cv::Range(0, k.height_px), [&](const cv::Range& rows) {
      shade_rows(rows.start, rows.end, world, scene, w_T_c, opt, radiance, out);
    }, opt.threads);
  } else {
    shade_rows(0, k.height_px, world, scene, w_T_c, opt, radiance, out);
  }
  out.pan_deg = world.self.pan_deg;
  out.tilt_deg = world.self.tilt_deg;
  out.objects = ground_truth(world, scene, camera_, w_T_c, out.ids, out.marker);
  out.ir_cm = ir_distances(world, scene, ir);
  out.image = develop(radiance, scene, out, camera_, w_T_c, vignette_, opt, seed);
  return out;
}

}  // namespace percept::sim
