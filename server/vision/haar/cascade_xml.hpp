#pragma once
// OpenCV's cascade file format (the one opencv_traincascade wrote and
// cv::CascadeClassifier reads): write ours, read it back.

#include <string>

#include "vision/haar/cascade.hpp"

namespace percept::vision {

void write_cascade_xml(const Cascade& cascade, const std::string& path);
// Throws std::runtime_error naming the file when it is missing, truncated
// or not a HAAR/BOOST cascade of stumps.
Cascade read_cascade_xml(const std::string& path);

}  // namespace percept::vision
