#pragma once
// What percept-train takes from a VOC dataset for one model: the object
// crops (grey at the window size for the cascade, colour for the SVM stage,
// with their team), every image as a background to mine negatives from, and
// the object's size for the ground prior, estimated from the head poses in
// percept-sim's manifest.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "camera/camera_model.hpp"
#include "camera/head_geometry.hpp"
#include "vision/detector/channel.hpp"
#include "vision/detector/ground_prior.hpp"
#include "vision/haar/cascade_trainer.hpp"

namespace percept::train {

struct GatherOptions {
  std::vector<std::string> voc_names;  // the VOC classes that are this model's objects
  cv::Size window{20, 20};
  double margin = 0.15;
  double outside = 0;  // share of a crop that may pass the image edge
  int min_box_px = 8;
  vision::Channel channel = vision::Channel::kGrey;  // what the cascade is trained on
  vision::Shape shape = vision::Shape::kBox;         // for the ground prior's size
  camera::Intrinsics intrinsics;
  camera::HeadGeometry head;
};

struct TrainingSet {
  std::vector<cv::Mat> positives;         // the channel, window-sized, and their mirror images
  std::vector<cv::Mat> colour_positives;  // colour crops, likewise
  std::vector<std::string> teams;         // per colour positive ("" without a team)
  std::vector<int> marker_px;             // per colour positive: VocObject::marker_px (-1: not counted)
  std::vector<vision::Background> backgrounds;
  std::vector<std::string> image_paths;   // per background
  std::vector<double> sizes_cm;           // GroundPrior size per whole object with a known head pose
  std::size_t images = 0;
};

TrainingSet gather(const std::string& dataset, const GatherOptions& options);

// Median of the estimates; 0 when there are none.
double median_size(std::vector<double> sizes_cm);
// How far the estimates stray from `size_cm`: the `quantile` of
// |estimate / size_cm - 1| (0 when there are none). Box heights stray as far
// from the ground prior, so this is the prior tolerance the model needs.
double size_spread(const std::vector<double>& sizes_cm, double size_cm, double quantile);

}  // namespace percept::train
