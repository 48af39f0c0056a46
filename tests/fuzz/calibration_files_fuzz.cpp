// Fuzzes the calibration's readers: the first byte picks the placements CSV
// (server/calibration/placement.hpp) or the model file (calibration.yml's
// text), the rest is the file. Any input either gives placements with a box
// and a positive distance, or a model whose every method places a sample
// object at a finite place or none; else a std::runtime_error naming the
// origin. Nothing else escapes.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "calibration/calibrator.hpp"
#include "calibration/placement.hpp"

namespace {

using namespace percept::calibration;

void check_placements(const std::string& text) {
  for (const auto& p : parse_placements(text, "fuzz.csv")) {
    if (!(p.seen.box.width > 0) || !(p.seen.box.height > 0) || !(p.truth.range_cm > 0)) std::abort();
    if (!std::isfinite(p.seen.centroid.x) || !std::isfinite(p.truth.bearing_deg)) std::abort();
  }
}

void check_model(const std::string& text) {
  const Calibrator c(GeometricModel({}, {}), CalibrationModel::load_text(text, "fuzz.yml"));
  Observation o;
  o.box = {300, 300, 20, 20};
  o.centroid = {310, 310};
  o.tilt_deg = 35;
  for (Method m : {Method::kSvr, Method::kGeometric, Method::kHybrid}) {
    const auto p = c.locate(m, o, c.model()->object_class, true);
    if (p && (!std::isfinite(p->bearing_deg) || !std::isfinite(p->range_cm))) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if (data[0] % 2 == 0) check_placements(text);
    else check_model(text);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    if (what.rfind("fuzz.", 0) != 0) std::abort();  // every error names its origin
  }
  return 0;
}
