#include "calibration/detected/detected_placements.hpp"

#include <cstdio>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "vision/stage/vision_stage.hpp"

namespace percept::calibration {

namespace {

double iou(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double inter = (a & b).area();
  const double uni = a.area() + b.area() - inter;
  return uni > 0 ? inter / uni : 0;
}

}  // namespace

void SeeingSettings::register_all(settings::Registry& r) {
  intrinsics.register_all(r, "camera.");
  head.register_all(r, "head.");
  r.add("vision.models_dir", &models_dir, "the detector's model folder (as perceptd's)");
  detect.register_all(r, "vision.");
}

vision::Detector SeeingSettings::detector(const std::string& object_class) const {
  vision::Detector d = vision::Detector::load(vision::find_models_dir(models_dir), {object_class});
  d.set_camera(camera::CameraModel(intrinsics));
  return d;
}

DetectedPlacements detect_placements(const std::vector<Placement>& placements, const std::string& image_root,
                                     const SeeingSettings& s, const std::string& object_class,
                                     const std::string& progress_label) {
  return detect_placements(placements, image_root, s.detector(object_class), s.detect.options(), s.head, object_class,
                           progress_label);
}

DetectedPlacements detect_placements(const std::vector<Placement>& placements, const std::string& image_root,
                                     const vision::Detector& detector, const vision::DetectOptions& options,
                                     const camera::HeadGeometry& head, const std::string& object_class,
                                     const std::string& progress_label) {
  DetectedPlacements out;
  for (std::size_t i = 0; i < placements.size(); ++i) {
    const Placement& p = placements[i];
    if (!progress_label.empty() && i % 100 == 0) {
      std::fprintf(stderr, "\r%s: %zu of %zu images", progress_label.c_str(), i, placements.size());
    }
    const cv::Mat image = p.image.empty() ? cv::Mat() : cv::imread((std::filesystem::path(image_root) / p.image).string());
    if (image.empty()) {
      ++out.no_image;
      continue;
    }
    if (out.image_size.area() == 0) out.image_size = image.size();
    const Eigen::Isometry3d pose = head.camera_in_robot(p.seen.pan_deg, p.seen.tilt_deg);
    const vision::Detection* best = nullptr;
    double best_iou = 0.3;  // at least this much overlap with the placed object
    const auto dets = detector.detect(image, options, &pose);
    for (const auto& d : dets) {
      const double o = d.cls == object_class ? iou(cv::Rect2d(d.box), p.seen.box) : 0;
      if (o > best_iou) {
        best_iou = o;
        best = &d;
      }
    }
    if (!best) {
      ++out.missed;
      continue;
    }
    Placement seen = p;
    seen.seen.box = cv::Rect2d(best->box);
    seen.seen.centroid = best->centroid;
    out.found.push_back(std::move(seen));
  }
  if (!progress_label.empty()) std::fprintf(stderr, "\r%s: %zu of %zu images\n", progress_label.c_str(), placements.size(), placements.size());
  return out;
}

}  // namespace percept::calibration
