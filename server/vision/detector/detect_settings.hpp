#pragma once
// The detector's run-time settings, as perceptd and percept-eval both read
// them: one set of names, help texts and defaults (DetectOptions' own), so
// that an evaluation runs what the service runs and a --set means the same
// to both.

#include <cstdint>
#include <string>

#include "settings/registry.hpp"
#include "vision/detector/detector.hpp"

namespace percept::vision {

class DetectSettings {
 public:
  // As `<prefix>min_size_px` and so on (perceptd and percept-eval: "vision.").
  void register_all(settings::Registry& registry, const std::string& prefix);
  // Throws std::invalid_argument naming the setting that is out of range.
  DetectOptions options() const;

 private:
  DetectOptions options_;  // the registry writes the rest straight into it
  // The scan's integers, which the registry reads as unsigned.
  std::uint32_t min_size_px_ = static_cast<std::uint32_t>(options_.scan.min_size.width);
  std::uint32_t min_neighbors_ = static_cast<std::uint32_t>(options_.scan.min_neighbors);
  std::string prefix_ = "vision.";  // register_all's, for the messages
};

}  // namespace percept::vision
