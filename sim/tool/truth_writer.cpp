#include "tool/truth_writer.hpp"

#include <cstdio>
#include <sstream>

namespace percept::sim {

std::string kind_name(Kind k) {
  switch (k) {
    case Kind::kBall: return "ball";
    case Kind::kTeammate: return "teammate";
    case Kind::kOpponent: return "opponent";
    case Kind::kGoal: return "goal";
    case Kind::kObstacle: return "obstacle";
  }
  return "unknown";
}

std::string team_name(Team t) { return t == Team::kYellow ? "yellow" : "blue"; }

bool must_find(const ObjectTruth& t) { return t.visible_fraction >= 0.5 && t.box.height >= 8; }

std::string voc_xml(const std::string& folder, const std::string& filename, const RenderedFrame& f) {
  std::ostringstream x;
  x << "<annotation>\n  <folder>" << folder << "</folder>\n  <filename>" << filename << "</filename>\n"
    << "  <source><database>percept-sim</database></source>\n"
    << "  <size><width>" << f.image.cols << "</width><height>" << f.image.rows << "</height><depth>3</depth></size>\n"
    << "  <segmented>0</segmented>\n";
  for (const auto& t : f.objects) {
    const std::string team = t.kind == Kind::kBall || t.kind == Kind::kObstacle ? "" : team_name(t.team);
    x << "  <object>\n    <name>" << kind_name(t.kind) << "</name>\n";
    if (!team.empty()) x << "    <team>" << team << "</team>\n";
    if (is_robot(t.kind)) x << "    <marker_px>" << t.marker_pixels << "</marker_px>\n";
    x << "    <pose>Unspecified</pose>\n    <truncated>" << (t.visible_fraction < 0.99 ? 1 : 0) << "</truncated>\n"
      << "    <difficult>" << (must_find(t) ? 0 : 1) << "</difficult>\n"
      << "    <bndbox><xmin>" << t.box.x + 1 << "</xmin><ymin>" << t.box.y + 1 << "</ymin><xmax>"
      << t.box.x + t.box.width << "</xmax><ymax>" << t.box.y + t.box.height << "</ymax></bndbox>\n"
      << "  </object>\n";
  }
  x << "</annotation>\n";
  return x.str();
}

namespace {

std::string floor_json(const FloorCellTruth& t) {
  std::ostringstream j;
  j << ", \"free_space\": {\"rows\": " << t.rows << ", \"cols\": " << t.cols << ", \"clear\": [";
  char buf[16];
  for (std::size_t i = 0; i < t.clear.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.3f", i ? ", " : "", static_cast<double>(t.clear[i]));
    j << buf;
  }
  j << "], \"footprint\": \"";
  for (auto f : t.footprint) j << (f ? '1' : '0');
  j << "\"}";
  return j.str();
}

}  // namespace

std::string manifest_line(const std::string& image, double lux, std::uint64_t seed, const World& w,
                          const RenderedFrame& f, const FloorCellTruth* floor) {
  std::ostringstream j;
  char buf[384];
  j << "{\"image\": \"" << image << "\", \"lux\": " << lux << ", \"seed\": " << seed;
  std::snprintf(buf, sizeof buf, ", \"robot\": {\"x_cm\": %.3f, \"y_cm\": %.3f, \"heading_deg\": %.3f}",
                w.self.pose.x_cm, w.self.pose.y_cm, w.self.pose.heading_deg);
  j << buf;
  std::snprintf(buf, sizeof buf, ", \"head\": {\"pan_deg\": %.3f, \"tilt_deg\": %.3f}", f.pan_deg, f.tilt_deg);
  j << buf << ", \"ir_cm\": [";
  for (std::size_t i = 0; i < f.ir_cm.size(); ++i) j << (i ? ", " : "") << f.ir_cm[i];
  j << "], \"objects\": [";
  bool first = true;
  for (const auto& t : f.objects) {
    std::snprintf(buf, sizeof buf,
                  "%s{\"kind\": \"%s\", \"team\": \"%s\", \"id\": %d, \"box\": [%d, %d, %d, %d], "
                  "\"centroid_px\": [%.2f, %.2f], \"visible_fraction\": %.4f, \"bearing_deg\": %.4f, "
                  "\"range_cm\": %.3f, \"marker_px\": %d, \"must_find\": %s}",
                  first ? "" : ", ", kind_name(t.kind).c_str(),
                  t.kind == Kind::kBall || t.kind == Kind::kObstacle ? "none" : team_name(t.team).c_str(), t.id, t.box.x, t.box.y,
                  t.box.width, t.box.height, t.centroid.x, t.centroid.y, t.visible_fraction, t.bearing_deg,
                  t.range_cm, t.marker_pixels, must_find(t) ? "true" : "false");
    j << buf;
    first = false;
  }
  j << "]";
  if (floor) j << floor_json(*floor);
  j << "}";
  return j.str();
}

}  // namespace percept::sim
