#pragma once
// The baseline's second half: pixels of one colour class clustered into
// blobs (8-connected components of the class map at a stride), each blob a
// detection at its centroid. Orange blobs are balls; yellow and blue blobs
// are goals when wide and large, else robot markers (the team colour).

#include <vector>

#include "vision/colour/colour_classifier.hpp"
#include "vision/dataset/voc.hpp"
#include "vision/detector/detector.hpp"

namespace percept::vision {

struct BlobOptions {
  int stride = 2;            // classify every stride-th pixel each way
  int min_pixels = 6;        // at the stride
  double goal_aspect = 2.0;  // yellow/blue blobs this much wider than tall ...
  int goal_min_width = 60;   // ... and this wide (px) are goals
};

std::vector<Detection> detect_blobs(const ColourClassifier& classifier, const cv::Mat& bgr, const BlobOptions& options);

// Pixel samples to train the classifier from a VOC image: colour-saturated
// pixels inside the objects' boxes (the ball orange, a robot's marker or a
// goal in its team colour) and pixels outside every box as background.
// Appends YCrCb rows scaled to 0..1 and labels.
void sample_pixels(const cv::Mat& bgr, const std::vector<VocObject>& objects, int per_object, int background,
                   cv::RNG& rng, cv::Mat& samples, cv::Mat& labels);

}  // namespace percept::vision
