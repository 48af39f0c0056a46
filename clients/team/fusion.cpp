#include "team/fusion.hpp"

#include <algorithm>
#include <tuple>

namespace percept::team {

std::optional<Thing> thing_of(v1::ObjectKind kind) {
  switch (kind) {
    case v1::BALL:
      return Thing::kBall;
    case v1::TEAMMATE:
    case v1::OPPONENT:
    case v1::OBSTACLE:
      return Thing::kRobot;
    default:
      return std::nullopt;
  }
}

double weight(double range_cm, double min_range_cm) { return 1.0 / std::max(range_cm, min_range_cm); }

FieldPoint weighted_mean(const std::vector<Observation>& seen, double min_range_cm) {
  double sum_w = 0, x = 0, y = 0;
  for (const auto& o : seen) {
    const double w = weight(o.range_cm, min_range_cm);
    sum_w += w;
    x += w * o.at.x_cm;
    y += w * o.at.y_cm;
  }
  if (sum_w == 0) return {};
  return {x / sum_w, y / sum_w};
}

namespace {

v1::ObjectKind robot_kind(const std::vector<Observation>& seen) {
  const auto count = [&](v1::ObjectKind k) {
    return std::count_if(seen.begin(), seen.end(), [k](const Observation& o) { return o.kind == k; });
  };
  const auto mates = count(v1::TEAMMATE), opponents = count(v1::OPPONENT);
  if (mates > opponents) return v1::TEAMMATE;
  if (opponents > mates) return v1::OPPONENT;
  return v1::OBSTACLE;
}

bool seen_by(const Fused& f, std::uint32_t robot_id) {
  return std::any_of(f.seen.begin(), f.seen.end(), [robot_id](const Observation& o) { return o.robot_id == robot_id; });
}

// The group `o` belongs to, or nullptr.
Fused* nearest_group(std::vector<Fused>& groups, const Observation& o, double gate_cm) {
  Fused* best = nullptr;
  double best_d = gate_cm;
  for (auto& g : groups) {
    if (g.thing != o.thing || seen_by(g, o.robot_id)) continue;
    const double d = distance_cm(g.at, o.at);
    if (d <= best_d) {
      best = &g;
      best_d = d;
    }
  }
  return best;
}

}  // namespace

std::vector<Fused> fuse(std::vector<Observation> observations, const FuseSettings& settings) {
  std::stable_sort(observations.begin(), observations.end(), [](const Observation& a, const Observation& b) {
    return std::tie(a.thing, a.range_cm, a.robot_id) < std::tie(b.thing, b.range_cm, b.robot_id);
  });
  std::vector<Fused> groups;
  for (const auto& o : observations) {
    const double gate = o.thing == Thing::kBall ? settings.ball_gate_cm : settings.robot_gate_cm;
    if (Fused* g = nearest_group(groups, o, gate)) {
      g->seen.push_back(o);
      g->at = weighted_mean(g->seen, settings.min_range_cm);
    } else {
      groups.push_back({o.thing, o.kind, o.at, {o}});
    }
  }
  for (auto& g : groups) {
    std::sort(g.seen.begin(), g.seen.end(),
              [](const Observation& a, const Observation& b) { return a.robot_id < b.robot_id; });
    if (g.thing == Thing::kRobot) g.kind = robot_kind(g.seen);
  }
  return groups;
}

}  // namespace percept::team
