#include "calibration/model.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "vision/haar/model_file.hpp"

namespace percept::calibration {

namespace fs = std::filesystem;

namespace {

void write_model(const CalibrationModel& m, cv::FileStorage& out) {
  out << "object_class" << m.object_class << "angle_bias_deg" << m.angle_bias_deg << "image_width_px" << m.image_width_px
      << "image_height_px" << m.image_height_px;
  m.svr_angle.write(out, "svr_angle");
  m.svr_dist.write(out, "svr_dist");
  m.hybrid_angle.write(out, "hybrid_angle");
  m.hybrid_dist.write(out, "hybrid_dist");
}

}  // namespace

void CalibrationModel::save(const std::string& dir, const std::string& manifest) const {
  fs::create_directories(dir);
  const std::string path = (fs::path(dir) / "calibration.yml.gz").string();
  cv::FileStorage out(path, cv::FileStorage::WRITE);
  if (!out.isOpened()) throw std::runtime_error(path + ": cannot write");
  write_model(*this, out);
  out.release();
  std::ofstream(fs::path(dir) / "manifest.yaml") << manifest;
}

std::string CalibrationModel::text() const {
  cv::FileStorage out(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  write_model(*this, out);
  return out.releaseAndGetString();
}

namespace {

CalibrationModel read_model(const cv::FileStorage& in, const std::string& path) {
  CalibrationModel m;
  try {
    in["object_class"] >> m.object_class;
    in["angle_bias_deg"] >> m.angle_bias_deg;
    in["image_width_px"] >> m.image_width_px;
    in["image_height_px"] >> m.image_height_px;
    m.svr_angle = Svr::read(in["svr_angle"], path + " svr_angle");
    m.svr_dist = Svr::read(in["svr_dist"], path + " svr_dist");
    m.hybrid_angle = Svr::read(in["hybrid_angle"], path + " hybrid_angle");
    m.hybrid_dist = Svr::read(in["hybrid_dist"], path + " hybrid_dist");
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": " + e.msg);
  }
  if (m.image_width_px < 16 || m.image_height_px < 16 || m.image_width_px > 16384 || m.image_height_px > 16384) {
    throw std::runtime_error(path + ": no image size");
  }
  if (m.object_class.empty()) throw std::runtime_error(path + ": no object_class");
  if (!std::isfinite(m.angle_bias_deg) || std::abs(m.angle_bias_deg) > 45) throw std::runtime_error(path + ": angle_bias_deg out of range");
  if (m.svr_angle.features() != 3 || m.svr_dist.features() != 1 || m.hybrid_angle.features() != 4 ||
      m.hybrid_dist.features() != 4) {
    throw std::runtime_error(path + ": a model has the wrong number of features");
  }
  return m;
}

}  // namespace

// Through the detector's model-file reader: OpenCV's YAML parser never sees
// the file as it is (it loops or throws on some malformed text).
CalibrationModel CalibrationModel::load(const std::string& dir) {
  const std::string path = (fs::path(dir) / "calibration.yml.gz").string();
  if (!fs::exists(path)) throw std::runtime_error(path + ": no such file (percept-train calibration writes it)");
  CalibrationModel m;
  vision::read_model_file(path, "calibration model", [&](const cv::FileStorage& in, const std::string& origin) {
    m = read_model(in, origin);
  });
  return m;
}

CalibrationModel CalibrationModel::load_text(const std::string& text, const std::string& origin) {
  CalibrationModel m;
  vision::read_model_text(text, origin, "calibration model", [&](const cv::FileStorage& in, const std::string& named) {
    m = read_model(in, named);
  });
  return m;
}

}  // namespace percept::calibration
