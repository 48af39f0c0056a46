#pragma once
// CalibrationModel: the learned calibrations of one object class, as
// percept-train calibration writes them into a model folder:
//   svr     the paper's two regression SVMs: (centroid x, y, head tilt) ->
//           angle, and box height -> distance; with the mean angle error of
//           its cross-validation kept for the paper's bias correction (5.1)
//   hybrid  the geometric model plus an SVR of each of its residuals, from
//           (centroid x, y, box height, head tilt)
// Files: DIR/calibration.yml.gz (the models) and DIR/manifest.yaml (what
// they were trained on and how well they did, for people).

#include <optional>
#include <string>
#include <vector>

#include "calibration/observation.hpp"
#include "calibration/svr.hpp"

namespace percept::calibration {

struct CalibrationModel {
  std::string object_class = "ball";
  Svr svr_angle, svr_dist, hybrid_angle, hybrid_dist;
  double angle_bias_deg = 0;  // added to svr's angle under bias correction
  // The size of the images it was trained on: pixels of other sizes are
  // scaled to it before the models see them.
  int image_width_px = 640, image_height_px = 480;

  static std::vector<double> svr_angle_features(const Observation& o) { return {o.centroid.x, o.centroid.y, o.tilt_deg}; }
  static std::vector<double> svr_dist_features(const Observation& o) { return {o.box.height}; }
  static std::vector<double> hybrid_features(const Observation& o) {
    return {o.centroid.x, o.centroid.y, o.box.height, o.tilt_deg};
  }

  // Writes DIR/calibration.yml.gz; `manifest` is written as DIR/manifest.yaml.
  void save(const std::string& dir, const std::string& manifest) const;
  // calibration.yml's text, uncompressed (what load_text reads).
  std::string text() const;
  // Throws std::runtime_error naming the file and what is missing or wrong.
  static CalibrationModel load(const std::string& dir);
  // The same from calibration.yml's text (uncompressed); `origin` names it.
  static CalibrationModel load_text(const std::string& text, const std::string& origin);
};

}  // namespace percept::calibration
