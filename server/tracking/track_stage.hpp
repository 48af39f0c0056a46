#pragma once
// TrackStage: the pipeline's "track" stage (docs/tracking.md). After the
// stages that give objects their bearing and range, it keeps a track per
// object in the robot frame and fills each object's velocity in cm/s
// (vx_cm_s, vy_cm_s), its track's age and state, the track number as the
// id of a ball or an obstacle (robots keep their team number, goals 0/1),
// and the paper's fuzzy velocity from the centroid's displacement since
// the track's last sighting, the head's (and, with a field pose, the
// body's) own motion taken out. Bad objects (a range or bearing that is
// not a number) are counted and left as they came.

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "camera/camera_model.hpp"
#include "camera/head_geometry.hpp"
#include "pipeline/stage.hpp"
#include "tracking/tracker.hpp"
#include "tracking/tracking_config.hpp"

namespace percept::tracking {

struct TrackFigures {
  std::uint64_t frames = 0;
  std::uint64_t live = 0, confirmed_live = 0;   // tracks now
  std::uint64_t started = 0, ended = 0;
  std::uint64_t resets = 0, zero_dt = 0;        // see TrackerCounts
  std::uint64_t bad_objects = 0;                // range or bearing not finite, or a negative range
  std::uint64_t untracked = 0;                  // objects without a position (no head pose)
};

class TrackStage final : public pipeline::Stage {
 public:
  // `intrinsics` at the capture size. Throws std::invalid_argument for
  // settings out of their range, naming them.
  TrackStage(const TrackingConfig& config, const camera::Intrinsics& intrinsics, const camera::HeadGeometry& head);

  std::string name() const override { return "track"; }
  void process(pipeline::FrameContext& context) override;

  // Safe to read from another thread.
  TrackFigures figures() const;
  // Of the last frame: the track id of each of its objects (0: none), also
  // for robots and goals, whose Object.id is not the track's.
  const std::vector<std::uint32_t>& last_track_ids() const { return last_ids_; }
  const Tracker& tracker() const { return tracker_; }

 private:
  Tracker::InView in_view(const pipeline::FrameContext& context) const;
  void write_object(v1::Object& o, Track& track, const pipeline::FrameContext& context) const;
  double difference_px(const v1::Object& o, const Track& track, const pipeline::FrameContext& context) const;
  Sighting sighting_of(const v1::Object& o, const Detection& d, const pipeline::FrameContext& context) const;

  TrackingConfig config_;
  camera::CameraModel camera_;
  camera::HeadGeometry head_;
  Tracker tracker_;
  std::vector<std::uint32_t> last_ids_;
  std::optional<Eigen::Isometry3d> camera_pose_;  // of the frame under way, when its head pose is known
  std::atomic<std::uint64_t> frames_{0}, live_{0}, confirmed_live_{0}, started_{0}, ended_{0}, resets_{0},
      zero_dt_{0}, bad_{0}, untracked_{0};
};

// The tracks' figures for the status line: " tracks=3/5 track_bad=0 ...".
std::string status_figures(const TrackFigures& f);

}  // namespace percept::tracking
