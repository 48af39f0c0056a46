#include "tracking/assignment.hpp"

#include <algorithm>
#include <limits>

namespace percept::tracking {
namespace {

// Least-cost perfect matching of a square matrix by shortest augmenting
// paths with row and column potentials. Returns the row of each column.
std::vector<int> hungarian(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows());
  const double inf = std::numeric_limits<double>::infinity();
  // Index 0 is a virtual column that starts each augmenting path.
  std::vector<double> row_pot(n + 1, 0), col_pot(n + 1, 0);
  std::vector<int> row_of(n + 1, 0), came_from(n + 1, 0);
  for (int row = 1; row <= n; ++row) {
    row_of[0] = row;
    int col = 0;
    std::vector<double> slack(n + 1, inf);
    std::vector<bool> done(n + 1, false);
    do {  // grow the tree of tight edges until it reaches a free column
      done[col] = true;
      const int r = row_of[col];
      double delta = inf;
      int next = 0;
      for (int c = 1; c <= n; ++c) {
        if (done[c]) continue;
        const double reduced = a(r - 1, c - 1) - row_pot[r] - col_pot[c];
        if (reduced < slack[c]) slack[c] = reduced, came_from[c] = col;
        if (slack[c] < delta) delta = slack[c], next = c;
      }
      for (int c = 0; c <= n; ++c) {
        if (done[c]) {
          row_pot[row_of[c]] += delta;
          col_pot[c] -= delta;
        } else {
          slack[c] -= delta;
        }
      }
      col = next;
    } while (row_of[col] != 0);
    do {  // flip the path back to the start
      const int prev = came_from[col];
      row_of[col] = row_of[prev];
      col = prev;
    } while (col != 0);
  }
  return {row_of.begin() + 1, row_of.end()};
}

}  // namespace

std::vector<int> assign(const Eigen::MatrixXd& cost, double gate) {
  const int tracks = static_cast<int>(cost.rows()), dets = static_cast<int>(cost.cols());
  std::vector<int> out(static_cast<std::size_t>(tracks), -1);
  const int n = std::max(tracks, dets);
  if (tracks == 0 || dets == 0) return out;
  // A pair over the gate, or with a padding row or column, costs more than
  // any set of gated pairs together: the most gated pairs win first.
  const double big = gate * (n + 1);
  Eigen::MatrixXd square = Eigen::MatrixXd::Constant(n, n, big);
  for (int t = 0; t < tracks; ++t) {
    for (int d = 0; d < dets; ++d) {
      if (cost(t, d) < gate) square(t, d) = cost(t, d);  // NaN stays out
    }
  }
  const std::vector<int> row_of = hungarian(square);
  for (int d = 0; d < dets; ++d) {
    const int t = row_of[static_cast<std::size_t>(d)] - 1;
    if (t < tracks && cost(t, d) < gate) out[static_cast<std::size_t>(t)] = d;
  }
  return out;
}

}  // namespace percept::tracking
