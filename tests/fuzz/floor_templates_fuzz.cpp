// Fuzzes the free-space floor template file (server/freespace/floor_model.hpp):
// any input is either refused with a named error code, or gives a model whose
// banks have one template slot per grid row, each of the cell size, and
// which the matcher can run on an image of the model's size (when small),
// giving finite values or NaN. Nothing escapes.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cell_grid/cell_grid.hpp"
#include "freespace/floor_matcher.hpp"
#include "freespace/floor_model.hpp"

using namespace percept::freespace;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const auto m = read_floor_model(bytes);
  if (!m) {
    if (m.error().code.empty() || m.error().message.empty()) std::abort();
    return 0;
  }
  const FloorModel& model = m.value();
  const percept::grid::CellGrid grid(model.rows, model.cols, model.image);
  for (const auto& b : model.banks) {
    if (static_cast<int>(b.templates.size()) != model.rows) std::abort();
    for (const auto& t : b.templates) {
      if (!t.empty() && t.size() != grid.cell_size()) std::abort();
    }
  }
  if (model.image.area() > 128 * 128 || model.banks.empty()) return 0;
  const cv::Mat image(model.image, CV_8UC3, cv::Scalar(60, 140, 60));
  FloorMatcher matcher({});
  const MatchResult r = matcher.match(image, model.banks.front(), grid, {}, 1.5);
  for (float v : r.normalised) {
    if (std::isinf(v)) std::abort();
  }
  return 0;
}
