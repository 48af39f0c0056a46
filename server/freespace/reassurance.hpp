#pragma once
// Recognition/reassurance (seed 001, 3.8): stored templates of what the
// goal-seeking behaviour looks for (the ball, the goal), each recorded from
// several positions, matched around the interest operator's peak, so the
// behaviour knows what it is looking at. Each template is tried at the
// scales that fit the region (from half to twice its size, steps of half an
// octave), by normalised cross-correlation (cv::TM_CCOEFF_NORMED) on the
// region shrunk until the template is at most 24 px long (a milliseconds'
// work, not tens); the best match at or over `min_score` names the peak.

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "error/result.hpp"

namespace percept::freespace {

struct Recognised {
  std::string label;
  double score = 0;  // -1..1
};

class Reassurance {
 public:
  // A template: BGR, at least 4x4 px.
  void add(std::string label, cv::Mat image);
  std::size_t size() const { return templates_.size(); }
  // The best match in `region` of `image` (clipped to it), if any reaches `min_score`.
  std::optional<Recognised> check(const cv::Mat& image, cv::Rect region, double min_score) const;

  // Every LABEL_*.png in `dir` (e.g. ball_1.png, goal_2.png); an error names
  // a folder that is missing, empty or holds an image that cannot be read.
  static Result<Reassurance> load(const std::string& dir);

 private:
  std::vector<std::pair<std::string, cv::Mat>> templates_;
};

}  // namespace percept::freespace
