// Fuzzes the model manifest parser (models/<name>/manifest.yaml): any input
// either gives a model description within its documented ranges or fails
// with a std::runtime_error naming the file; nothing else escapes.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "vision/detector/detector.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto m = percept::vision::parse_model_info(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
    if (m.cls.empty() || !(m.margin >= 0 && m.margin <= 2) || !(m.outside >= 0 && m.outside <= 0.9) ||
        !(m.object_size_cm >= 0 && m.object_size_cm <= 1000)) {
      std::abort();
    }
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).find("fuzz.yaml") == std::string::npos) std::abort();  // must name the file
  }
  return 0;
}
