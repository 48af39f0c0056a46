#include "vision/haar/cascade_xml.hpp"

#include <stdexcept>

#include <opencv2/core/persistence.hpp>

#include "vision/haar/model_file.hpp"

namespace percept::vision {

void write_cascade_xml(const Cascade& c, const std::string& path) {
  cv::FileStorage fs(path, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_XML);
  if (!fs.isOpened()) throw std::runtime_error(path + ": cannot write the cascade");
  fs << "cascade" << "{";
  fs << "stageType" << "BOOST" << "featureType" << "HAAR";
  fs << "height" << c.window.height << "width" << c.window.width;
  fs << "stageParams" << "{" << "boostType" << "GAB" << "maxDepth" << 1 << "}";
  fs << "featureParams" << "{" << "maxCatCount" << 0 << "featSize" << 1 << "mode" << "CORE" << "}";
  fs << "stageNum" << static_cast<int>(c.stages.size());
  fs << "stages" << "[";
  for (const Stage& st : c.stages) {
    fs << "{" << "maxWeakCount" << static_cast<int>(st.stumps.size()) << "stageThreshold" << st.threshold;
    fs << "weakClassifiers" << "[";
    for (const Stump& s : st.stumps) {
      fs << "{" << "internalNodes" << "[:" << 0 << -1 << s.feature << s.threshold << "]";
      fs << "leafValues" << "[:" << s.left << s.right << "]" << "}";
    }
    fs << "]" << "}";
  }
  fs << "]";
  fs << "features" << "[";
  for (const HaarFeature& f : c.features) {
    fs << "{" << "rects" << "[";
    for (int i = 0; i < f.count; ++i) {
      const auto& r = f.rects[static_cast<std::size_t>(i)];
      fs << "[:" << r.rect.x << r.rect.y << r.rect.width << r.rect.height << r.weight << "]";
    }
    fs << "]" << "}";
  }
  fs << "]" << "}";
}

Cascade read_cascade_xml(const std::string& path) {
  const cv::FileStorage fs = open_model_file(path, "cascade file");
  const cv::FileNode root = fs["cascade"];
  const auto fail = [&](const std::string& why) { return std::runtime_error(path + ": " + why); };
  if (root.empty()) throw fail("no <cascade> element");
  if (static_cast<std::string>(root["stageType"]) != "BOOST" || static_cast<std::string>(root["featureType"]) != "HAAR") {
    throw fail("not a BOOST cascade of HAAR features");
  }
  Cascade c;
  c.window = {static_cast<int>(root["width"]), static_cast<int>(root["height"])};
  if (c.window.width < 4 || c.window.height < 4) throw fail("bad window size");
  for (const auto& fn : root["features"]) {
    HaarFeature f;
    f.kind = HaarKind::kEdgeX2;  // the kind is not stored; the rectangles are what counts
    for (const auto& r : fn["rects"]) {
      if (r.size() != 5 || f.count == 3) throw fail("a feature rectangle is not x y w h weight");
      std::vector<float> v;
      r >> v;
      f.rects[static_cast<std::size_t>(f.count++)] = {
          cv::Rect(static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]), static_cast<int>(v[3])), v[4]};
    }
    if (f.count == 0) throw fail("a feature without rectangles");
    if ((f.rects[0].rect & cv::Rect({0, 0}, c.window)) != f.rects[0].rect) throw fail("a feature outside the window");
    c.features.push_back(f);
  }
  for (const auto& sn : root["stages"]) {
    Stage st;
    st.threshold = static_cast<float>(sn["stageThreshold"]);
    for (const auto& wn : sn["weakClassifiers"]) {
      std::vector<float> nodes, leaves;
      wn["internalNodes"] >> nodes;
      wn["leafValues"] >> leaves;
      if (nodes.size() != 4 || leaves.size() != 2) throw fail("only stumps (one node, two leaves) are supported");
      Stump s{static_cast<int>(nodes[2]), nodes[3], leaves[0], leaves[1]};
      if (s.feature < 0 || s.feature >= static_cast<int>(c.features.size())) throw fail("a stump names a missing feature");
      st.stumps.push_back(s);
    }
    c.stages.push_back(st);
  }
  if (c.stages.empty() || static_cast<int>(root["stageNum"]) != static_cast<int>(c.stages.size())) {
    throw fail("truncated: stageNum does not match the stages present");
  }
  return c;
}

}  // namespace percept::vision
