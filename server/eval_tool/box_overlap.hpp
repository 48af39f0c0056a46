#pragma once
// How much two pixel boxes overlap, the matching rule of every evaluation
// here (detections to labels, frame objects to the simulator's truth).

#include <opencv2/core/types.hpp>

namespace percept::eval {

// Intersection over union of two boxes (0 when neither has an area).
double iou(const cv::Rect& a, const cv::Rect& b);

}  // namespace percept::eval
