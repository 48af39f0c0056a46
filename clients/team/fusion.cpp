#include "team/fusion.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>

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

bool share_a_robot(const Fused& a, const Fused& b) {
  for (const auto& x : a.seen) {
    for (const auto& y : b.seen) {
      if (x.robot_id == y.robot_id) return true;
    }
  }
  return false;
}

double nearest_range(const Fused& f) {
  double r = f.seen.front().range_cm;
  for (const auto& o : f.seen) r = std::min(r, o.range_cm);
  return r;
}

// The two groups nearest each other that may merge: same thing, within its
// gate, no robot in both. nullopt: none may.
std::optional<std::pair<std::size_t, std::size_t>> closest_pair(const std::vector<Fused>& groups,
                                                                const FuseSettings& s) {
  std::optional<std::pair<std::size_t, std::size_t>> best;
  double best_d = 0;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    for (std::size_t j = i + 1; j < groups.size(); ++j) {
      const Fused &a = groups[i], &b = groups[j];
      const double gate = a.thing == Thing::kBall ? s.ball_gate_cm : s.robot_gate_cm;
      if (a.thing != b.thing || share_a_robot(a, b)) continue;
      const double d = distance_cm(a.at, b.at);
      if (d <= gate && (!best || d < best_d)) {
        best = {i, j};
        best_d = d;
      }
    }
  }
  return best;
}

}  // namespace

std::vector<Fused> fuse(const std::vector<Observation>& observations, const FuseSettings& settings) {
  std::vector<Fused> groups;
  for (const auto& o : observations) groups.push_back({o.thing, o.kind, o.at, {o}});
  while (const auto pair = closest_pair(groups, settings)) {
    Fused& into = groups[pair->first];
    auto& from = groups[pair->second].seen;
    into.seen.insert(into.seen.end(), from.begin(), from.end());
    into.at = weighted_mean(into.seen, settings.min_range_cm);
    groups.erase(groups.begin() + static_cast<std::ptrdiff_t>(pair->second));
  }
  for (auto& g : groups) {
    std::sort(g.seen.begin(), g.seen.end(),
              [](const Observation& a, const Observation& b) { return a.robot_id < b.robot_id; });
    if (g.thing == Thing::kRobot) g.kind = robot_kind(g.seen);
  }
  std::stable_sort(groups.begin(), groups.end(), [](const Fused& a, const Fused& b) {
    return std::make_pair(a.thing, nearest_range(a)) < std::make_pair(b.thing, nearest_range(b));
  });
  return groups;
}

}  // namespace percept::team
