#pragma once
// The interest operator (seed 001, 3.5, eq. 6): the 3x3 kernel of -1 with 8
// at its centre over the grid of normalised values D/E, a second derivative
// that peaks on a cell unlike its neighbours (a ball, a goal's post) and not
// on a wide region of the same (a wall, the carpet). Cells not evaluated
// count as clear floor (1), so the grid's edges do not light up. The single
// highest response is the peak, if it reaches `min_response`.

#include <optional>
#include <vector>

namespace percept::freespace {

struct InterestPeak {
  int cell = -1;  // row * cols + col
  double response = 0;
};

std::vector<double> interest_responses(const std::vector<float>& normalised, int rows, int cols);
std::optional<InterestPeak> interest_peak(const std::vector<float>& normalised, int rows, int cols, double min_response);

}  // namespace percept::freespace
