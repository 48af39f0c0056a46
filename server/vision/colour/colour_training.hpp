#pragma once
// Trains the colour baseline from a VOC dataset (percept-train colour and
// percept-eval colour share it).

#include <string>

#include "vision/colour/colour_classifier.hpp"

namespace percept::vision {

struct ColourTrainOptions {
  SvmKernel kernel = SvmKernel::kRbf;
  int images = 200;          // images sampled from the dataset
  int per_object = 12;       // pixel samples per object
  int background = 30;       // background pixel samples per image
  std::uint64_t seed = 1;
};

// Returns the classifier; `samples` (if not null) gets the number of pixels it learnt from.
ColourClassifier train_colour(const std::string& dataset, const ColourTrainOptions& options, int* samples = nullptr);

}  // namespace percept::vision
