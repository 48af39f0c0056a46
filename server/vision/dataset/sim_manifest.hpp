#pragma once
// The per-image facts percept-sim writes beside a VOC dataset
// (manifest.jsonl, one JSON object per image): illumination and the head's
// pan and tilt. Datasets from elsewhere have no manifest: every image is then
// "unknown" lux with no head pose.

#include <map>
#include <optional>
#include <string>

namespace percept::vision {

struct ImageFacts {
  std::string lux = "unknown";
  std::optional<double> pan_deg, tilt_deg;
};

// Keyed by image file name. A missing manifest gives an empty map; a line
// that is not JSON throws std::runtime_error naming the file and line.
std::map<std::string, ImageFacts> read_sim_manifest(const std::string& dataset_dir);

}  // namespace percept::vision
