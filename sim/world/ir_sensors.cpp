#include "world/ir_sensors.hpp"

#include <algorithm>
#include <cmath>

namespace percept::sim {

void IrSensorsSpec::register_all(settings::Registry& r, const std::string& p) {
  IrGeometry::register_all(r, p);
  r.add(p + "height_cm", &height_cm, "beam height above the floor");
  r.add(p + "max_range_cm", &max_range_cm, "distance reported when the beam hits nothing");
}

std::array<double, 5> ir_distances(const World& world, const Scene& scene, const IrSensorsSpec& spec) {
  std::array<double, 5> out{};
  const double z = spec.height_cm;
  const Pose& me = world.self.pose;
  for (std::size_t i = 0; i < spec.mounts.size(); ++i) {
    const IrMount& m = spec.mounts[i];
    const double a = (me.heading_deg + m.angle_deg) * M_PI / 180.0;
    const Eigen::Vector2d dir(std::cos(a), std::sin(a)), side(-dir.y(), dir.x());
    const Eigen::Vector3d o3 = robot_to_world(me, {m.x_cm, m.y_cm, z});
    double best = spec.max_range_cm;
    for (double off : {-spec.beam_width_cm / 2, 0.0, spec.beam_width_cm / 2}) {
      const Eigen::Vector2d o = Eigen::Vector2d(o3.x(), o3.y()) + off * side;
      for (const Body& b : scene.bodies) {
        std::optional<double> t;
        if (const auto* s = std::get_if<Sphere>(&b.shape)) {
          const double dz = z - s->centre.z();
          if (std::fabs(dz) >= s->radius) continue;
          t = ray_circle_2d(o, dir, {s->centre.x(), s->centre.y()}, std::sqrt(s->radius * s->radius - dz * dz));
        } else if (const auto* c = std::get_if<Cylinder>(&b.shape)) {
          if (z < c->base_z || z > c->base_z + c->height) continue;
          t = ray_circle_2d(o, dir, c->axis_xy, c->radius);
        } else if (const auto* x = std::get_if<Box>(&b.shape)) {
          if (z < x->lo.z() || z > x->hi.z()) continue;
          t = ray_box_2d(o, dir, {x->lo.x(), x->lo.y()}, {x->hi.x(), x->hi.y()});
        }
        if (t) best = std::min(best, *t);
      }
    }
    out[i] = best;
  }
  return out;
}

}  // namespace percept::sim
