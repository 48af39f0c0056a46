#include "world/scenario.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "world/world_generator.hpp"

namespace percept::sim {
namespace {

double num(const YAML::Node& n, const char* key, double fallback) {
  return n && n[key] ? n[key].as<double>() : fallback;
}

std::vector<Waypoint> path_of(const YAML::Node& n) {
  std::vector<Waypoint> out;
  if (!n) return out;
  for (const auto& k : n) {
    if (!k.IsSequence() || k.size() != 4) throw std::runtime_error("a path point is [t_s, x_cm, y_cm, heading_deg]");
    out.push_back({k[0].as<double>(), k[1].as<double>(), k[2].as<double>(), k[3].as<double>()});
  }
  return out;
}

}  // namespace

std::pair<double, double> Scenario::head_at(double t) const {
  if (head.empty()) return {world.self.pan_deg, world.self.tilt_deg};
  if (t <= head.front().t_s) return {head.front().pan_deg, head.front().tilt_deg};
  for (std::size_t i = 1; i < head.size(); ++i) {
    if (t < head[i].t_s) {
      const double f = (t - head[i - 1].t_s) / (head[i].t_s - head[i - 1].t_s);
      return {head[i - 1].pan_deg + f * (head[i].pan_deg - head[i - 1].pan_deg),
              head[i - 1].tilt_deg + f * (head[i].tilt_deg - head[i - 1].tilt_deg)};
    }
  }
  return {head.back().pan_deg, head.back().tilt_deg};
}

Scenario Scenario::from_yaml(const std::string& yaml, const std::string& origin) {
  Scenario s;
  s.world = demo_world();
  try {
    const YAML::Node root = YAML::Load(yaml);
    s.duration_s = num(root, "duration_s", s.duration_s);
    if (root["lux"]) s.lux = root["lux"].as<double>();
    if (const auto me = root["self"]) {
      auto& self = s.world.self;
      self.pose = {num(me, "x", self.pose.x_cm), num(me, "y", self.pose.y_cm), num(me, "heading", self.pose.heading_deg)};
      self.pan_deg = num(me, "pan", self.pan_deg);
      self.tilt_deg = num(me, "tilt", self.tilt_deg);
      self.path = path_of(me["path"]);
      if (const auto h = me["head"]) {
        for (const auto& k : h) s.head.push_back({k[0].as<double>(), k[1].as<double>(), k[2].as<double>()});
      }
      // A fixed head is a keyframe too: perceptd --sim puts the firmware's
      // pose into self each frame, and the setpoint must not follow it.
      if (s.head.empty()) s.head.push_back({0, self.pan_deg, self.tilt_deg});
    }
    if (const auto b = root["ball"]) {
      s.world.ball.pos_cm = {num(b, "x", s.world.ball.pos_cm.x()), num(b, "y", s.world.ball.pos_cm.y())};
      s.world.ball.vel_cm_s = {num(b, "vx", 0), num(b, "vy", 0)};
    }
    if (const auto rs = root["robots"]) {
      s.world.robots.clear();
      for (const auto& r : rs) {
        RobotSpec spec;
        const std::string team = r["team"] ? r["team"].as<std::string>() : "blue";
        if (team != "blue" && team != "yellow") throw std::runtime_error("team must be blue or yellow, not " + team);
        spec.team = team == "blue" ? Team::kBlue : Team::kYellow;
        spec.id = r["id"] ? r["id"].as<int>() : 0;
        spec.pose = {num(r, "x", 0), num(r, "y", 0), num(r, "heading", 0)};
        spec.path = path_of(r["path"]);
        s.world.robots.push_back(spec);
      }
    }
    if (const auto os = root["obstacles"]) {
      s.world.obstacles.clear();
      for (const auto& o : os) {
        s.world.obstacles.push_back({{num(o, "x", 0), num(o, "y", 0)}, num(o, "radius", 10), num(o, "height", 25),
                                     {0.35f, 0.35f, 0.38f}});
      }
    }
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(origin + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(origin + ": " + e.what());
  }
  return s;
}

Scenario Scenario::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the scenario");
  std::stringstream ss;
  ss << in.rdbuf();
  return from_yaml(ss.str(), path);
}

Scenario Scenario::demo() {
  Scenario s;
  s.world = demo_world();
  s.duration_s = 12;
  s.world.ball.pos_cm = {-20, 60};
  s.world.ball.vel_cm_s = {-15, -45};
  s.head = {{0, 25, 35}, {4, -10, 30}, {8, -35, 28}, {12, 0, 35}};
  s.world.robots[2].path = {{0, 10, -30, 0}, {6, 40, 40, 90}, {12, 10, -30, 180}};
  s.world.robots[3].path = {{0, 60, 20, 180}, {12, -30, 70, 180}};
  return s;
}

}  // namespace percept::sim
