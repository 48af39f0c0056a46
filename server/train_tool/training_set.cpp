#include "train_tool/training_set.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vision/dataset/sim_manifest.hpp"
#include "vision/dataset/voc.hpp"
#include "vision/detector/ground_prior.hpp"

namespace percept::train {

double median_size(std::vector<double> h) {
  if (h.empty()) return 0;
  std::nth_element(h.begin(), h.begin() + static_cast<long>(h.size() / 2), h.end());
  return h[h.size() / 2];
}

double size_spread(const std::vector<double>& sizes, double size_cm, double quantile) {
  if (sizes.empty() || size_cm <= 0) return 0;
  std::vector<double> off;
  for (const double s : sizes) off.push_back(std::abs(s / size_cm - 1));
  const auto k = std::min(off.size() - 1, static_cast<std::size_t>(quantile * static_cast<double>(off.size())));
  std::nth_element(off.begin(), off.begin() + static_cast<long>(k), off.end());
  return off[k];
}

TrainingSet gather(const std::string& dataset, const GatherOptions& o) {
  const auto images = vision::read_voc(dataset);
  const auto facts = vision::read_sim_manifest(dataset);
  const camera::CameraModel cam(o.intrinsics);
  TrainingSet ts;
  ts.images = images.size();
  for (const auto& img : images) {
    const cv::Mat colour = cv::imread(img.image_path, cv::IMREAD_COLOR);
    if (colour.empty()) throw std::runtime_error(img.image_path + ": cannot read the image");
    const cv::Mat grey = vision::channel_of(colour, o.channel);
    std::optional<Eigen::Isometry3d> pose;
    const auto f = facts.find(std::filesystem::path(img.image_path).filename().string());
    if (f != facts.end() && f->second.tilt_deg && colour.cols == o.intrinsics.width_px) {
      pose = o.head.camera_in_robot(f->second.pan_deg.value_or(0), *f->second.tilt_deg);
    }
    vision::Background bg{grey, {}};
    for (const auto& obj : img.objects) {
      if (std::find(o.voc_names.begin(), o.voc_names.end(), obj.name) == o.voc_names.end()) continue;
      bg.avoid.push_back(obj.box);
      if (obj.difficult || obj.box.height < o.min_box_px) continue;
      if (pose && !obj.truncated) {
        if (const auto h = vision::GroundPrior::fit_size(o.shape, cam, *pose, obj.box)) ts.sizes_cm.push_back(*h);
      }
      if (obj.truncated && o.outside <= 0) continue;
      const auto sq = vision::object_crop(obj.box, {obj.box.x + obj.box.width / 2, obj.box.y + obj.box.height / 2}, o.margin,
                                          grey.size(), o.outside, static_cast<double>(o.window.width) / o.window.height);
      if (!sq) continue;
      cv::Mat crop, flipped;
      cv::resize(vision::crop_with_border(grey, *sq), crop, o.window, 0, 0, cv::INTER_AREA);
      cv::flip(crop, flipped, 1);
      ts.positives.push_back(crop);
      ts.positives.push_back(flipped);
      const cv::Mat c = vision::crop_with_border(colour, *sq);
      cv::Mat cf;
      cv::flip(c, cf, 1);
      ts.colour_positives.push_back(c);
      ts.colour_positives.push_back(cf);
      for (int copy = 0; copy < 2; ++copy) {
        ts.teams.push_back(obj.team);
        ts.marker_px.push_back(obj.marker_px);
      }
    }
    ts.backgrounds.push_back(std::move(bg));
    ts.image_paths.push_back(img.image_path);
    if (ts.backgrounds.size() % 50 == 0 || ts.backgrounds.size() == images.size()) {
      std::fprintf(stderr, "reading %zu/%zu images, %zu positives\n", ts.backgrounds.size(), images.size(), ts.positives.size());
    }
  }
  return ts;
}

}  // namespace percept::train
