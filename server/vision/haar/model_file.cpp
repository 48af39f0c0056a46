#include "vision/haar/model_file.hpp"

#include <stdexcept>

namespace percept::vision {

cv::FileStorage open_model_file(const std::string& path, const std::string& what) {
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": not a readable " + what + " (" + e.msg + ")");
  }
  if (!fs.isOpened()) throw std::runtime_error(path + ": cannot open the " + what);
  return fs;
}

}  // namespace percept::vision
