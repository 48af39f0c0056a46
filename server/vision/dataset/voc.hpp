#pragma once
// PASCAL VOC datasets: a folder with JPEGImages/ (any image format OpenCV
// reads), Annotations/*.xml and optionally ImageSets/Main/<set>.txt. The
// format percept-sim writes and most labelling tools export, so users can
// train on real images of their own field the same way.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace percept::vision {

struct VocObject {
  std::string name;   // the class as written
  std::string team;   // <team> (percept-sim: the robot's marker colour), or empty
  cv::Rect box;       // 0-based, exclusive right/bottom
  bool difficult = false;
  bool truncated = false;
  // <marker_px> (percept-sim, robots): how many pixels show the team marker;
  // -1 when the annotation does not say.
  int marker_px = -1;
};

// Whether the object's team can be told from the image: it has a <team>,
// and its marker shows in at least kMinMarkerPixels pixels (or the
// annotation does not count them: a labelling tool's team is taken as seen).
constexpr int kMinMarkerPixels = 12;
bool team_visible(const std::string& team, int marker_px);
inline bool team_visible(const VocObject& o) { return team_visible(o.team, o.marker_px); }

struct VocImage {
  std::string image_path;
  cv::Size size;
  std::vector<VocObject> objects;
};

// Reads every annotation of `image_set` (ImageSets/Main/<set>.txt), or every
// file in Annotations/ when that list does not exist. Throws
// std::runtime_error naming the file for a missing folder or a malformed
// annotation.
std::vector<VocImage> read_voc(const std::string& root, const std::string& image_set = "all");

}  // namespace percept::vision
