#pragma once
// Tracker: the tracks of one robot's camera, one constant-velocity Kalman
// filter each, in the robot frame (x forward, y left, cm). Per frame: time
// step from the capture times, the robot's own motion taken out when its
// field pose is known at both frames, prediction, gated least-cost
// assignment per class, update, and the lifecycle (tentative -> confirmed
// after confirm_hits; ended after end_misses, tentative_end_misses or
// max_coast_s). A capture time going backwards drops every track (counted).

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "frame_source/frame_source.hpp"
#include "time/monotonic.hpp"
#include "tracking/constant_velocity_filter.hpp"
#include "tracking/tracking_config.hpp"

namespace percept::tracking {

// What may join what: a ball only a ball track, a goal only a goal's; a
// robot of either team and an obstacle are one class, since a robot whose
// marker leaves the view is reported as an obstacle.
enum class TrackClass { kBall, kGoal, kBody };

// One detection in the robot frame, with its covariance (cm^2).
struct Detection {
  TrackClass cls = TrackClass::kBall;
  Eigen::Vector2d position_cm{0, 0};
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
};

// Where a track's object was last seen, for the fuzzy velocity: its
// centroid, the pixel its floor point had then, that floor point now (moved
// with the robot's own motion), and the frame's number.
struct Sighting {
  std::optional<Eigen::Vector2d> centroid_px, floor_px;
  Eigen::Vector2d floor_cm{0, 0};
  std::uint64_t frame_number = 0;
};

struct Track {
  Track(std::uint32_t track_id, TrackClass track_class, const ConstantVelocityFilter& f)
      : id(track_id), cls(track_class), filter(f) {}

  std::uint32_t id = 0;  // from 1
  TrackClass cls = TrackClass::kBall;
  ConstantVelocityFilter filter;
  std::uint32_t hits = 1, misses = 0, age_frames = 1;
  bool confirmed = false;
  Micros last_seen_us = 0;
  Sighting sighting;
};

struct TrackerCounts {
  std::uint64_t resets = 0;   // capture time went backwards: every track dropped
  std::uint64_t zero_dt = 0;  // frames at the same capture time as the last
  std::uint64_t started = 0, confirmed = 0, ended = 0;
};

class Tracker {
 public:
  explicit Tracker(const TrackingConfig& config);

  // Whether a track's predicted position is where the camera looks; a
  // track out of view takes no miss (it coasts, up to max_coast_s).
  using InView = std::function<bool(const Track&)>;

  // One frame at `t_us` (robot at `pose` when known). Returns, per
  // detection, the id of the track it joined or started.
  std::vector<std::uint32_t> step(Micros t_us, const std::optional<capture::FieldPose>& pose,
                                  const std::vector<Detection>& detections, const InView& in_view = {});

  const std::vector<Track>& tracks() const { return tracks_; }
  Track* find(std::uint32_t id);
  const TrackerCounts& counts() const { return counts_; }

 private:
  void advance(Micros t_us, const std::optional<capture::FieldPose>& pose);
  void take_out_own_motion(const capture::FieldPose& from, const capture::FieldPose& to);
  std::vector<int> associate(const std::vector<Detection>& detections) const;
  void end_lost(Micros t_us);

  TrackingConfig config_;
  std::vector<Track> tracks_;
  std::optional<Micros> last_t_us_;
  std::optional<capture::FieldPose> last_pose_;
  std::uint32_t next_id_ = 1;
  TrackerCounts counts_;
};

// A detection at polar (bearing, range) with the noise of `config`.
Detection detection_at(TrackClass cls, double bearing_deg, double range_cm, const TrackingConfig& config);

}  // namespace percept::tracking
