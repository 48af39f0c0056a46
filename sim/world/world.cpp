#include "world/world.hpp"

#include <algorithm>
#include <cmath>

namespace percept::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

Pose pose_at(const std::vector<Waypoint>& path, double t, const Pose& fallback) {
  if (path.empty()) return fallback;
  if (t <= path.front().t_s) return {path.front().x_cm, path.front().y_cm, path.front().heading_deg};
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (t < path[i].t_s) {
      const auto& a = path[i - 1];
      const auto& b = path[i];
      const double f = (t - a.t_s) / (b.t_s - a.t_s);
      const double turn = std::remainder(b.heading_deg - a.heading_deg, 360.0);  // the short way round
      return {a.x_cm + f * (b.x_cm - a.x_cm), a.y_cm + f * (b.y_cm - a.y_cm), a.heading_deg + f * turn};
    }
  }
  const auto& l = path.back();
  return {l.x_cm, l.y_cm, l.heading_deg};
}

Eigen::Vector2d velocity_on(const std::vector<Waypoint>& path, double t) {
  if (path.size() < 2) return Eigen::Vector2d::Zero();
  const double h = 0.01;
  const Pose a = pose_at(path, t - h, {}), b = pose_at(path, t + h, {});
  return Eigen::Vector2d(b.x_cm - a.x_cm, b.y_cm - a.y_cm) / (2 * h);
}

}  // namespace

void FieldSpec::register_all(settings::Registry& r, const std::string& p) {
  r.add(p + "length_cm", &length_cm, "field length between the goal lines");
  r.add(p + "width_cm", &width_cm, "field width between the touch lines");
  r.add(p + "border_cm", &border_cm, "carpet between the outer lines and the wall");
  r.add(p + "line_width_cm", &line_width_cm, "width of the white lines");
  r.add(p + "goal_width_cm", &goal_width_cm, "inner width of a goal");
  r.add(p + "ball_radius_cm", &ball_radius_cm, "ball radius (a golf ball: 2.15)");
  r.add(p + "robot_radius_cm", &robot_radius_cm, "robot radius");
  r.add(p + "robot_height_cm", &robot_height_cm, "robot height");
}

void body_bounds(const Body& b, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  if (const auto* s = std::get_if<Sphere>(&b.shape)) {
    lo = s->centre.array() - s->radius;
    hi = s->centre.array() + s->radius;
  } else if (const auto* c = std::get_if<Cylinder>(&b.shape)) {
    lo = {c->axis_xy.x() - c->radius, c->axis_xy.y() - c->radius, c->base_z};
    hi = {c->axis_xy.x() + c->radius, c->axis_xy.y() + c->radius, c->base_z + c->height};
  } else {
    const auto& x = std::get<Box>(b.shape);
    lo = x.lo;
    hi = x.hi;
  }
}

Rgb World::team_colour(Team t) { return t == Team::kYellow ? Rgb{0.85f, 0.75f, 0.08f} : Rgb{0.08f, 0.22f, 0.75f}; }

Eigen::Vector3d world_to_robot(const Pose& r, const Eigen::Vector3d& p) {
  const double c = std::cos(r.heading_deg * kDeg), s = std::sin(r.heading_deg * kDeg);
  const double dx = p.x() - r.x_cm, dy = p.y() - r.y_cm;
  return {c * dx + s * dy, -s * dx + c * dy, p.z()};
}

Eigen::Vector3d robot_to_world(const Pose& r, const Eigen::Vector3d& p) {
  const double c = std::cos(r.heading_deg * kDeg), s = std::sin(r.heading_deg * kDeg);
  return {r.x_cm + c * p.x() - s * p.y(), r.y_cm + s * p.x() + c * p.y(), p.z()};
}

void World::step(double dt) {
  time_s += dt;
  self.pose = pose_at(self.path, time_s, self.pose);
  for (auto& r : robots) r.pose = pose_at(r.path, time_s, r.pose);

  // The ball rolls, slows down, and bounces off the walls and robots.
  const double speed = ball.vel_cm_s.norm();
  if (speed > 0) {
    const double slower = std::max(0.0, speed - ball_friction_cm_s2 * dt);
    ball.vel_cm_s *= slower / speed;
  }
  ball.pos_cm += ball.vel_cm_s * dt;
  const double wall_x = field.length_cm / 2 + field.border_cm - field.ball_radius_cm;
  const double wall_y = field.width_cm / 2 + field.border_cm - field.ball_radius_cm;
  for (int axis = 0; axis < 2; ++axis) {
    const double lim = axis == 0 ? wall_x : wall_y;
    if (std::fabs(ball.pos_cm[axis]) > lim) {
      ball.pos_cm[axis] = std::copysign(lim, ball.pos_cm[axis]);
      ball.vel_cm_s[axis] = -ball.vel_cm_s[axis] * wall_restitution;
    }
  }
  std::vector<Eigen::Vector2d> centres{{self.pose.x_cm, self.pose.y_cm}};
  for (const auto& r : robots) centres.emplace_back(r.pose.x_cm, r.pose.y_cm);
  for (const auto& c : centres) {
    const Eigen::Vector2d d = ball.pos_cm - c;
    const double reach = field.robot_radius_cm + field.ball_radius_cm;
    if (d.norm() < reach && d.norm() > 1e-9) {
      const Eigen::Vector2d n = d.normalized();
      ball.pos_cm = c + n * reach;
      const double vn = ball.vel_cm_s.dot(n);
      if (vn < 0) ball.vel_cm_s -= (1 + wall_restitution) * vn * n;
    }
  }
}

Scene World::scene() const {
  Scene s;
  const auto add_object = [&](Kind k, Team t, int id, Eigen::Vector3d c, Eigen::Vector2d v, double h) {
    s.objects.push_back(WorldObject{k, t, id, c, v, h});
    return static_cast<int>(s.objects.size()) - 1;
  };

  // Ball.
  {
    const Eigen::Vector3d c(ball.pos_cm.x(), ball.pos_cm.y(), field.ball_radius_cm);
    const int o = add_object(Kind::kBall, Team::kYellow, 0, c, ball.vel_cm_s, 2 * field.ball_radius_cm);
    Body b{Sphere{c, field.ball_radius_cm}, Rgb{0.95f, 0.32f, 0.04f}, o};
    b.specular = 0.6;
    b.velocity_cm_s = ball.vel_cm_s;
    s.bodies.push_back(b);
  }
  // Robots: dark bodies, the team colour as a disc on the top.
  for (const auto& r : robots) {
    const Kind k = r.team == self.team ? Kind::kTeammate : Kind::kOpponent;
    const Eigen::Vector2d v = velocity_on(r.path, time_s);
    const int o = add_object(k, r.team, r.id, {r.pose.x_cm, r.pose.y_cm, field.robot_height_cm / 2}, v,
                             field.robot_height_cm);
    Body b{Cylinder{{r.pose.x_cm, r.pose.y_cm}, field.robot_radius_cm, 0, field.robot_height_cm},
           Rgb{0.06f, 0.06f, 0.07f}, o};
    b.top_colour = team_colour(r.team);
    b.top_marker_radius = 0.55 * field.robot_radius_cm;
    b.velocity_cm_s = v;
    s.bodies.push_back(b);
  }
  // Goals: a coloured back and sides behind each goal line, open to the field.
  for (int side : {-1, 1}) {
    const Team t = side < 0 ? Team::kYellow : Team::kBlue;
    const double gx = side * field.length_cm / 2;
    const double back = gx + side * field.goal_depth_cm;
    const double hw = field.goal_width_cm / 2, wall = 2.0, h = field.goal_height_cm;
    const int o = add_object(Kind::kGoal, t, side < 0 ? 0 : 1, {gx, 0, h / 2}, {0, 0}, h);
    const Rgb c = team_colour(t);
    const double x0 = std::min(gx, back), x1 = std::max(gx, back);
    s.bodies.push_back(Body{Box{{std::min(back, back + side * wall), -hw - wall, 0},
                                {std::max(back, back + side * wall), hw + wall, h}}, c, o});
    s.bodies.push_back(Body{Box{{x0, hw, 0}, {x1, hw + wall, h}}, c, o});
    s.bodies.push_back(Body{Box{{x0, -hw - wall, 0}, {x1, -hw, h}}, c, o});
  }
  // Obstacles.
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const auto& ob = obstacles[i];
    const int o = add_object(Kind::kObstacle, Team::kYellow, static_cast<int>(i),
                             {ob.centre_cm.x(), ob.centre_cm.y(), ob.height_cm / 2}, {0, 0}, ob.height_cm);
    s.bodies.push_back(Body{Cylinder{ob.centre_cm, ob.radius_cm, 0, ob.height_cm}, ob.colour, o});
  }
  // The walls around the carpet (light grey boards).
  const double X = field.length_cm / 2 + field.border_cm, Y = field.width_cm / 2 + field.border_cm, t = 3;
  const double H = field.wall_height_cm;
  const Rgb wall{0.72f, 0.72f, 0.70f};
  for (const Box& b : {Box{{X, -Y - t, 0}, {X + t, Y + t, H}}, Box{{-X - t, -Y - t, 0}, {-X, Y + t, H}},
                       Box{{-X, Y, 0}, {X, Y + t, H}}, Box{{-X, -Y - t, 0}, {X, -Y, H}}}) {
    Body w{b, wall};
    w.boundary = true;
    s.bodies.push_back(w);
  }
  // Distractors.
  for (const auto& d : distractors) {
    if (d.shape == DistractorSpec::Shape::kSphere) {
      s.bodies.push_back(Body{Sphere{d.centre_cm, d.radius_cm}, d.colour});
    } else {
      s.bodies.push_back(
          Body{Cylinder{{d.centre_cm.x(), d.centre_cm.y()}, d.radius_cm, d.centre_cm.z(), d.height_cm}, d.colour});
    }
  }
  return s;
}

}  // namespace percept::sim
