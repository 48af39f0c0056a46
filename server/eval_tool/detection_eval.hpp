#pragma once
// Scoring detections against a labelled image, per model and per
// illumination level.
//
// Matching rule: a detection matches a ground-truth object of its model's
// dataset classes (the manifest's voc_names) if their boxes overlap with
// IoU >= 0.5 (PASCAL VOC's rule); each object matches at most one
// detection, best IoU first. Objects marked difficult (less than half
// visible, or under 8 px tall, for percept-sim data) count neither way: a
// detection of one is neither a hit nor a false alarm.
//
// Classification rate (the paper's Tables 4 and 6, "objects classified
// correctly"): the share of the objects that must be found which are
// detected with the right class. For ball and goal it equals the recall.
// For robots the class includes the team colour (teammate or opponent
// follows from it), which can only be told where the marker shows: a robot
// whose marker is in view (vision::team_visible) needs its own team; one
// whose marker is out of view (cut by the image's top edge, or seen from
// below its top) is right reported as "team unknown", or with its own team,
// and wrong with the other. So a wrong team is always an error, and
// "unknown" only where nobody could tell. The rate is also given over the
// robots whose marker is in view alone.

#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "eval_tool/box_overlap.hpp"
#include "vision/dataset/voc.hpp"
#include "vision/detector/detector.hpp"

namespace percept::eval {

struct Tally {
  long images = 0, must = 0, found = 0, classified = 0, false_alarms = 0;
  // Objects whose team can be told (vision::team_visible; every object
  // without a team), and robots reported with their team unknown.
  long must_marker_seen = 0, classified_marker_seen = 0, team_unknown = 0;
  // Of the false alarms of a model with teams, those reported with their
  // team unknown: perceptd sends these as OBSTACLE (a robot of either team,
  // or an obstacle), the others as a teammate or an opponent.
  long false_alarms_team_unknown = 0;
  // Of the false alarms, those whose box lies mostly (kOnHidden of it)
  // inside the box of an object of the class that nobody must find (a
  // VOC "difficult" one: under half of it in view, or under 8 px tall):
  // a part of it in view, boxed. Still false alarms (under IoU 0.5 with
  // the truth's box, that of all its pixels in view, often in pieces round
  // an object in front); counted apart to tell them from detections of
  // nothing.
  long false_alarms_on_hidden = 0;
  std::map<int, std::pair<long, long>> by_height;  // height bucket (px, lower edge) -> (must, found)
  double cascade_ms = 0, svm_ms = 0;
  double prior_ms = 0, channel_ms = 0, resize_ms = 0, integral_ms = 0, windows_ms = 0;  // of cascade_ms
  long band_pixels = 0;
  std::vector<long> rejected_at;  // windows rejected per stage
  long windows = 0, cascade_accepted = 0, svm_rejected = 0, edge_candidates = 0, marker_candidates = 0;
  std::vector<cv::Rect> missed, false_alarm_boxes, wrong_team;  // of the last image scored
};

constexpr double kOnHidden = 0.7;

// Adds one image's result for model `m` to `t`.
void score(const vision::ModelInfo& m, const std::vector<vision::VocObject>& truth,
           const std::vector<vision::Detection>& detections, const vision::ModelStats& stats, Tally& t);


// The last image's errors, by kind: "miss", "false_alarm", "wrong_team".
struct ErrorBoxes {
  const char* kind;
  const std::vector<cv::Rect>* boxes;
};
std::array<ErrorBoxes, 3> errors_of(const Tally& t);

// Draws the last image's errors of model `cls` from `t` onto `image` (red:
// missed, magenta: false alarm, yellow: wrong team), over a thin white box
// for each of the model's detections.
void draw_errors(cv::Mat& image, const Tally& t, const std::vector<vision::Detection>& detections, const std::string& cls);

}  // namespace percept::eval
