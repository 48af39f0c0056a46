#pragma once
// Merging what several robots see into one picture of the field: each
// observation (already a field point, see field.hpp) is associated with the
// others of the same thing within a gate and the group's position is their
// inverse-range-weighted mean (a nearer robot sees better: the camera's
// range error grows with range, so weight 1 / range, with range held to at
// least min_range_cm so a touching object cannot take all the weight).

#include <cstdint>
#include <optional>
#include <vector>

#include "percept.pb.h"
#include "team/field.hpp"

namespace percept::team {

// What is merged: the ball, and robots (teammate, opponent, or obstacle:
// a robot whose team marker is out of view). Goals stand still and are not.
enum class Thing { kBall, kRobot };

std::optional<Thing> thing_of(v1::ObjectKind kind);

struct Observation {
  std::uint32_t robot_id = 0;  // who saw it
  Thing thing = Thing::kBall;
  v1::ObjectKind kind = v1::BALL;  // as that robot reported it
  FieldPoint at;
  double range_cm = 0;
};

struct FuseSettings {
  double ball_gate_cm = 30;   // groups of one ball's observations merge when their positions are this near
  double robot_gate_cm = 40;  // likewise for a robot (18 cm across, seen at its near side)
  double min_range_cm = 10;   // ranges below count as this in the weight
  // A robot's range is to its near side: its point is put this much
  // farther along the bearing, at its centre (robots are 18 cm across).
  double robot_radius_cm = 9;
};

struct Fused {
  Thing thing = Thing::kBall;
  // A robot's: TEAMMATE or OPPONENT when more of its observations say so
  // than the other, else OBSTACLE. BALL for the ball.
  v1::ObjectKind kind = v1::BALL;
  FieldPoint at;
  std::vector<Observation> seen;  // one per robot that saw it, by robot id
};

// 1 / max(range_cm, min_range_cm).
double weight(double range_cm, double min_range_cm);
FieldPoint weighted_mean(const std::vector<Observation>& seen, double min_range_cm);

// Groups the observations: each starts a group, then the two nearest
// groups of one thing (distance between their merged positions) are merged
// while they are within the gate and no robot is in both (one robot seeing
// two balls sees two balls). Order-free: the pair that fits best goes first.
// Balls first, then robots, each by the nearest range it was seen at.
std::vector<Fused> fuse(const std::vector<Observation>& observations, const FuseSettings& settings);

}  // namespace percept::team
