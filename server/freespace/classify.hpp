#pragma once
// The adaptive threshold (seed 001, eq. 3) over one frame's normalised cell
// values n = D/E (1 on clear floor, larger the worse the cell matches).
// Eq. 3 as printed sums the differences from the mean, which is zero by
// construction; we take the sample standard deviation it evidently means
// (the squares restored) and place the threshold one deviation above the
// mean, held between a floor and a ceiling in units of the clear-floor
// spread the capture measured, so that a frame of clear floor (deviation
// near zero) is not cut through its noise and a frame mostly occupied
// (deviation large) does not call occupied cells free.

#include <cstdint>
#include <vector>

namespace percept::freespace {

enum class Cell : std::uint8_t { kOccupied = 0, kFree = 1, kUnknown = 2 };

struct ThresholdSettings {
  double floor_k = 3;    // threshold at least 1 + floor_k * spread
  double ceiling_k = 6;  // and at most 1 + ceiling_k * spread
  double cut_margin = 1.5;           // a byte is an outlier beyond this times the clear-floor cut
  double max_outlier_share = 0.005;  // a cell with more outlier bytes than this share is occupied
};

struct Classified {
  std::vector<Cell> cells;
  double threshold = 0;
  double mean = 0, deviation = 0;  // of the finite values (eq. 3)
};

// `normalised`, `outliers`: row-major, NaN for a cell not evaluated
// (unknown). `spread`: the clear-floor spread of n from the capture. A cell
// is occupied above the threshold or with too many outlier bytes.
Classified classify(const std::vector<float>& normalised, const std::vector<float>& outliers, double spread,
                    const ThresholdSettings& settings);

}  // namespace percept::freespace
