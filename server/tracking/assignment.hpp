#pragma once
// Which detection joins which track: the assignment of least total cost
// (Hungarian method, O(n^3)) among the pairs under the gate. Greedy by
// cost would do for objects far apart, but two crossing objects are exactly
// where the cheapest single pair can force a wrong second one; with a
// handful of objects a frame the exact method costs microseconds.

#include <vector>

#include <Eigen/Core>

namespace percept::tracking {

// cost(t, d): the squared Mahalanobis distance of detection d from track t.
// Returns for each track the detection it gets, or -1. Pairs at or over
// `gate` are never made; among assignments, the one with the most pairs
// under the gate wins, then the one of least total cost. gate > 0.
std::vector<int> assign(const Eigen::MatrixXd& cost, double gate);

}  // namespace percept::tracking
