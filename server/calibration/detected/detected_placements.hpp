#pragma once
// Placements as the detector sees them: each placement's image goes through
// the detector (with the ground prior of its head pose) and the detection of
// the placed class that overlaps the recorded box best replaces the box and
// centroid. This is the end-to-end view the calibration is trained and
// measured on (a calibration never gets a true centroid at run time).

#include <string>
#include <vector>

#include "calibration/placement.hpp"
#include "camera/head_geometry.hpp"
#include "settings/registry.hpp"
#include "vision/detector/detect_settings.hpp"
#include "vision/detector/detector.hpp"

namespace percept::calibration {

// What the tools that see placements need: the camera and head (camera.*,
// head.*) and the detector (vision.models_dir and vision.*), as perceptd's.
struct SeeingSettings {
  camera::Intrinsics intrinsics;
  camera::HeadGeometry head;
  std::string models_dir = "models";
  vision::DetectSettings detect;

  void register_all(settings::Registry& registry);
  // The detector of `object_class` from vision.models_dir; throws naming what is missing.
  vision::Detector detector(const std::string& object_class) const;
};

struct DetectedPlacements {
  std::vector<Placement> found;  // in the order given, the missed left out
  std::size_t missed = 0;        // no detection of the class overlapping the box
  std::size_t no_image = 0;      // no image, or one that cannot be read
  cv::Size image_size;           // of the images read (the first one's)
};

// `image_root`: the folder image paths are relative to (the CSV's).
// Progress goes to stderr every 100 placements when `progress_label` is set.
DetectedPlacements detect_placements(const std::vector<Placement>& placements, const std::string& image_root,
                                     const vision::Detector& detector, const vision::DetectOptions& options,
                                     const camera::HeadGeometry& head, const std::string& object_class,
                                     const std::string& progress_label = "");
DetectedPlacements detect_placements(const std::vector<Placement>& placements, const std::string& image_root,
                                     const SeeingSettings& settings, const std::string& object_class,
                                     const std::string& progress_label = "");

}  // namespace percept::calibration
