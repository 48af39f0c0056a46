#pragma once
// Opening a model file (OpenCV FileStorage: XML, YAML, gzipped) for
// reading, with errors that name the file and what it should hold.

#include <string>

#include <opencv2/core.hpp>

namespace percept::vision {

// Throws std::runtime_error "<path>: not a readable <what> (...)" when OpenCV
// cannot parse it, "<path>: cannot open the <what>" when it is missing.
cv::FileStorage open_model_file(const std::string& path, const std::string& what);

}  // namespace percept::vision
