#include "vision/dataset/voc.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

namespace percept::vision {

namespace fs = std::filesystem;
namespace pt = boost::property_tree;

namespace {

VocImage read_annotation(const fs::path& xml, const fs::path& root) {
  pt::ptree tree;
  try {
    pt::read_xml(xml.string(), tree);
  } catch (const pt::xml_parser_error& e) {
    throw std::runtime_error(xml.string() + ": not a VOC annotation: " + e.message());
  }
  const auto ann = tree.get_child_optional("annotation");
  if (!ann) throw std::runtime_error(xml.string() + ": no <annotation>");
  VocImage img;
  const std::string file = ann->get<std::string>("filename", "");
  if (file.empty()) throw std::runtime_error(xml.string() + ": no <filename>");
  img.image_path = (root / ann->get<std::string>("folder", "JPEGImages") / file).string();
  if (!fs::exists(img.image_path)) img.image_path = (root / "JPEGImages" / file).string();
  img.size = {ann->get<int>("size.width", 0), ann->get<int>("size.height", 0)};
  for (const auto& [key, node] : *ann) {
    if (key != "object") continue;
    VocObject o;
    o.name = node.get<std::string>("name", "");
    o.team = node.get<std::string>("team", "");
    try {
      // VOC boxes are 1-based and inclusive.
      const int x0 = node.get<int>("bndbox.xmin"), y0 = node.get<int>("bndbox.ymin");
      const int x1 = node.get<int>("bndbox.xmax"), y1 = node.get<int>("bndbox.ymax");
      if (x1 < x0 || y1 < y0) throw std::runtime_error("empty box");
      o.box = cv::Rect(x0 - 1, y0 - 1, x1 - x0 + 1, y1 - y0 + 1);
    } catch (const std::exception& e) {
      throw std::runtime_error(xml.string() + ": object '" + o.name + "' has no valid <bndbox> (" + e.what() + ")");
    }
    o.difficult = node.get<int>("difficult", 0) != 0;
    o.truncated = node.get<int>("truncated", 0) != 0;
    if (node.get_child_optional("marker_px")) {
      const auto px = node.get_optional<int>("marker_px");
      if (!px || *px < 0) throw std::runtime_error(xml.string() + ": object '" + o.name + "' has a <marker_px> that is not a count");
      o.marker_px = *px;
    }
    img.objects.push_back(o);
  }
  return img;
}

}  // namespace

bool team_visible(const std::string& team, int marker_px) {
  return !team.empty() && (marker_px < 0 || marker_px >= kMinMarkerPixels);
}

std::vector<VocImage> read_voc(const std::string& root_dir, const std::string& image_set) {
  const fs::path root(root_dir);
  if (!fs::is_directory(root / "Annotations")) throw std::runtime_error(root_dir + ": no Annotations/ folder (not a VOC dataset)");
  std::vector<fs::path> xmls;
  const fs::path list = root / "ImageSets" / "Main" / (image_set + ".txt");
  if (fs::exists(list)) {
    std::ifstream in(list);
    for (std::string id; std::getline(in, id);) {
      if (!id.empty()) xmls.push_back(root / "Annotations" / (id.substr(0, id.find(' ')) + ".xml"));
    }
  } else {
    for (const auto& e : fs::directory_iterator(root / "Annotations")) {
      if (e.path().extension() == ".xml") xmls.push_back(e.path());
    }
    std::sort(xmls.begin(), xmls.end());
  }
  std::vector<VocImage> out;
  for (const auto& x : xmls) out.push_back(read_annotation(x, root));
  return out;
}

}  // namespace percept::vision
