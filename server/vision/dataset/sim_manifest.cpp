#include "vision/dataset/sim_manifest.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

namespace percept::vision {

std::map<std::string, ImageFacts> read_sim_manifest(const std::string& dataset_dir) {
  namespace fs = std::filesystem;
  namespace pt = boost::property_tree;
  std::map<std::string, ImageFacts> out;
  const fs::path path = fs::path(dataset_dir) / "manifest.jsonl";
  std::ifstream in(path);
  if (!in) return out;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.empty()) continue;
    pt::ptree j;
    try {
      std::istringstream s(line);
      pt::read_json(s, j);
      ImageFacts f;
      if (const auto lux = j.get_optional<std::string>("lux")) f.lux = *lux;
      if (const auto pan = j.get_optional<double>("head.pan_deg")) f.pan_deg = *pan;
      if (const auto tilt = j.get_optional<double>("head.tilt_deg")) f.tilt_deg = *tilt;
      out[fs::path(j.get<std::string>("image")).filename().string()] = f;
    } catch (const pt::ptree_error& e) {
      throw std::runtime_error(path.string() + ":" + std::to_string(n) + ": " + e.what());
    }
  }
  return out;
}

}  // namespace percept::vision
