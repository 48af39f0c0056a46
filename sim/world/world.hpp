#pragma once
// The simulated world: a small-size (F180-style) field with white lines and
// two coloured goals inside low walls, the ball, robots of two teams with
// coloured top markers, static obstacles, things off the field that look a
// little like the ball or a robot, and our robot with its pan-tilt head.
// World frame: origin at the centre spot, x toward the blue goal, y left,
// z up, centimetres; headings in degrees, counter-clockwise from +x.

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "settings/registry.hpp"
#include "world/shapes.hpp"

namespace percept::sim {

enum class Kind { kBall, kTeammate, kOpponent, kGoal, kObstacle };
// A robot of either team.
inline bool is_robot(Kind k) { return k == Kind::kTeammate || k == Kind::kOpponent; }
enum class Team { kYellow, kBlue };

struct Rgb {
  float r, g, b;  // linear reflectance 0..1
};

struct FieldSpec {
  double length_cm = 400;
  double width_cm = 300;
  double border_cm = 40;       // carpet between the outer line and the wall
  double line_width_cm = 2;
  double centre_radius_cm = 40;
  double goal_width_cm = 70;
  double goal_depth_cm = 18;
  double goal_height_cm = 15;
  double wall_height_cm = 15;
  double ball_radius_cm = 2.15;  // a golf ball, as in the F180 league
  double robot_radius_cm = 9;    // 18 cm diameter
  double robot_height_cm = 15;

  void register_all(settings::Registry& registry, const std::string& prefix);
};

// A keyframe of a scripted path.
struct Waypoint {
  double t_s;
  double x_cm, y_cm, heading_deg;
};

struct Pose {
  double x_cm = 0, y_cm = 0, heading_deg = 0;
};

struct RobotSpec {
  Team team = Team::kBlue;
  int id = 0;
  Pose pose;
  std::vector<Waypoint> path;  // empty: stays put
};

struct ObstacleSpec {
  Eigen::Vector2d centre_cm;
  double radius_cm = 10, height_cm = 25;
  Rgb colour{0.35f, 0.35f, 0.38f};
};

// Not on the field and not a ground-truth object: orange-ish things, robot-
// like boxes, people's feet beyond the wall.
struct DistractorSpec {
  enum class Shape { kSphere, kCylinder } shape = Shape::kCylinder;
  Eigen::Vector3d centre_cm;  // cylinders: base centre
  double radius_cm = 5, height_cm = 10;
  Rgb colour{0.8f, 0.4f, 0.15f};
};

struct SelfRobot {
  Team team = Team::kYellow;
  Pose pose{-100, 0, 0};
  std::vector<Waypoint> path;
  double pan_deg = 0, tilt_deg = 35;
};

struct BallState {
  Eigen::Vector2d pos_cm{0, 0};
  Eigen::Vector2d vel_cm_s{0, 0};
};

// A ground-truth object: what a detector should find.
struct WorldObject {
  Kind kind;
  Team team;  // robots and goals
  int id;
  Eigen::Vector3d centre_cm;      // ball centre; robot/obstacle axis at half height; goal mouth centre
  Eigen::Vector2d velocity_cm_s;
  double height_cm;
};

// A solid to render, belonging to ground-truth object `object` (or -1).
struct Body {
  std::variant<Sphere, Cylinder, Box> shape;
  Rgb colour;
  int object = -1;
  double specular = 0;         // the ball's shine
  Rgb top_colour{0, 0, 0};     // robots: the team marker on the top cap
  double top_marker_radius = 0;
  Eigen::Vector2d velocity_cm_s{0, 0};
  bool boundary = false;       // one of the four walls round the carpet
};

// The axis-aligned box that holds a body.
void body_bounds(const Body& body, Eigen::Vector3d& lo, Eigen::Vector3d& hi);

struct Scene {
  std::vector<WorldObject> objects;
  std::vector<Body> bodies;
};

class World {
 public:
  FieldSpec field;
  SelfRobot self;
  BallState ball;
  std::vector<RobotSpec> robots;
  std::vector<ObstacleSpec> obstacles;
  std::vector<DistractorSpec> distractors;
  double time_s = 0;
  double ball_friction_cm_s2 = 25;  // rolling deceleration on carpet
  double wall_restitution = 0.6;

  // Advances time: scripted paths and the ball's rolling and bouncing.
  void step(double dt_s);

  Scene scene() const;
  // Our robot's pose in the world (x, y at the mass centre on the floor).
  Pose self_pose() const { return self.pose; }

  static Rgb team_colour(Team t);
};

// Robot frame <-> world frame for our robot.
Eigen::Vector3d world_to_robot(const Pose& robot, const Eigen::Vector3d& p_world);
Eigen::Vector3d robot_to_world(const Pose& robot, const Eigen::Vector3d& p_robot);

}  // namespace percept::sim
