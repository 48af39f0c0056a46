#include "tracking/track_stage.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "tracking/fuzzy_velocity.hpp"

namespace percept::tracking {
namespace {

void check(const TrackingConfig& c) {
  check(c.fuzzy);
  const auto positive = [](double v, const char* key) {
    if (!(v > 0)) throw std::invalid_argument(std::string("tracking.") + key + " must be above 0");
  };
  positive(c.bearing_sigma_deg, "bearing_sigma_deg");
  positive(c.range_sigma_cm, "range_sigma_cm");
  positive(c.accel_sigma_cm_s2, "accel_sigma_cm_s2");
  positive(c.init_speed_sigma_cm_s, "init_speed_sigma_cm_s");
  positive(c.gate_chi2, "gate_chi2");
  positive(c.max_coast_s, "max_coast_s");
  if (!(c.range_sigma_frac >= 0)) throw std::invalid_argument("tracking.range_sigma_frac must be 0 or more");
  if (c.confirm_hits < 1 || c.end_misses < 1 || c.tentative_end_misses < 1) {
    throw std::invalid_argument("tracking.confirm_hits, end_misses and tentative_end_misses must be 1 or more");
  }
}

TrackClass class_of(v1::ObjectKind kind) {
  if (kind == v1::BALL) return TrackClass::kBall;
  if (kind == v1::GOAL) return TrackClass::kGoal;
  return TrackClass::kBody;
}

// A position from an earlier stage: one of its sources is set.
bool has_position(const v1::Object& o) {
  return o.bearing_source() != v1::SOURCE_UNSPECIFIED || o.range_source() != v1::SOURCE_UNSPECIFIED;
}

double image_diagonal_px(const pipeline::FrameContext& c) {
  double w = c.out.image_width_px(), h = c.out.image_height_px();
  if (w == 0 || h == 0) w = c.camera.image.cols, h = c.camera.image.rows;
  return std::hypot(w, h);
}

}  // namespace

TrackStage::TrackStage(const TrackingConfig& config, const camera::Intrinsics& intrinsics,
                       const camera::HeadGeometry& head)
    : config_(config), camera_(intrinsics), head_(head), tracker_(config) {
  check(config_);
}

void TrackStage::process(pipeline::FrameContext& context) {
  ++frames_;
  camera_pose_.reset();
  if (context.head) camera_pose_ = head_.camera_in_robot(context.head->pan_deg, context.head->tilt_deg);
  auto& objects = *context.out.mutable_objects();
  std::vector<Detection> detections;
  std::vector<int> index;  // of each detection's object
  for (int i = 0; i < objects.size(); ++i) {
    const v1::Object& o = objects[i];
    if (!has_position(o)) {
      ++untracked_;
      continue;
    }
    if (!std::isfinite(o.bearing_deg()) || !std::isfinite(o.range_cm()) || o.range_cm() < 0) {
      ++bad_;
      continue;
    }
    detections.push_back(detection_at(class_of(o.kind()), o.bearing_deg(), o.range_cm(), config_));
    index.push_back(i);
  }
  const std::vector<std::uint32_t> ids =
      tracker_.step(context.camera.t_capture_us, context.field_pose, detections, in_view(context));
  last_ids_.assign(static_cast<std::size_t>(objects.size()), 0);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    Track* track = tracker_.find(ids[k]);
    if (!track) continue;
    v1::Object& o = objects[index[k]];
    last_ids_[static_cast<std::size_t>(index[k])] = ids[k];
    write_object(o, *track, context);
    track->sighting = sighting_of(o, detections[k], context);
  }
  const TrackerCounts& n = tracker_.counts();
  live_ = tracker_.tracks().size();
  confirmed_live_ = static_cast<std::uint64_t>(
      std::count_if(tracker_.tracks().begin(), tracker_.tracks().end(), [](const Track& t) { return t.confirmed; }));
  started_ = n.started;
  ended_ = n.ended;
  resets_ = n.resets;
  zero_dt_ = n.zero_dt;
}

// With the head pose known: whether a track's predicted floor point falls
// in the image. None (every track can miss) without it or when switched off.
Tracker::InView TrackStage::in_view(const pipeline::FrameContext& c) const {
  if (!config_.coast_out_of_view || !camera_pose_) return {};
  const double w = c.out.image_width_px() ? c.out.image_width_px() : c.camera.image.cols;
  const double h = c.out.image_height_px() ? c.out.image_height_px() : c.camera.image.rows;
  return [this, w, h](const Track& t) {
    const Eigen::Vector2d p = t.filter.position();
    const auto px = camera::robot_to_pixel(camera_, *camera_pose_, {p.x(), p.y(), 0.0});
    return px && px->x() >= 0 && px->y() >= 0 && px->x() < w && px->y() < h;
  };
}

void TrackStage::write_object(v1::Object& o, Track& track, const pipeline::FrameContext& context) const {
  const Eigen::Vector2d v = track.filter.velocity();
  o.set_vx_cm_s(static_cast<float>(v.x()));
  o.set_vy_cm_s(static_cast<float>(v.y()));
  o.set_track_age_frames(track.age_frames);
  o.set_track_confirmed(track.confirmed);
  if (o.kind() == v1::BALL || o.kind() == v1::OBSTACLE) o.set_id(track.id);
  const double diagonal = image_diagonal_px(context);
  if (!track.sighting.centroid_px || !o.has_centroid() || diagonal <= 0) return;  // no displacement known
  const Memberships m = memberships(config_.fuzzy, difference_px(o, track, context) / diagonal);
  o.mutable_velocity()->set_low(static_cast<float>(m.low));
  o.mutable_velocity()->set_medium(static_cast<float>(m.medium));
  o.mutable_velocity()->set_high(static_cast<float>(m.high));
}

// difP: the centroid's displacement per frame since the track's last
// sighting, less the image motion the head's and body's own motion gave a
// point standing still there (when the head pose is known at both frames).
double TrackStage::difference_px(const v1::Object& o, const Track& track, const pipeline::FrameContext& c) const {
  const Sighting& s = track.sighting;
  Eigen::Vector2d expected = *s.centroid_px;
  if (s.floor_px && camera_pose_) {
    const auto now = camera::robot_to_pixel(camera_, *camera_pose_, {s.floor_cm.x(), s.floor_cm.y(), 0.0});
    if (now) expected += *now - *s.floor_px;
  }
  const Eigen::Vector2d centroid(o.centroid().x_px(), o.centroid().y_px());
  const double frames = c.camera.number > s.frame_number ? static_cast<double>(c.camera.number - s.frame_number) : 1;
  return (centroid - expected).norm() / frames;
}

Sighting TrackStage::sighting_of(const v1::Object& o, const Detection& d, const pipeline::FrameContext& c) const {
  Sighting s;
  s.frame_number = c.camera.number;
  s.floor_cm = d.position_cm;
  if (o.has_centroid()) s.centroid_px = Eigen::Vector2d(o.centroid().x_px(), o.centroid().y_px());
  if (camera_pose_) {
    if (const auto px = camera::robot_to_pixel(camera_, *camera_pose_, {d.position_cm.x(), d.position_cm.y(), 0.0})) {
      s.floor_px = *px;
    }
  }
  return s;
}

TrackFigures TrackStage::figures() const {
  return {frames_, live_, confirmed_live_, started_, ended_, resets_, zero_dt_, bad_, untracked_};
}

std::string status_figures(const TrackFigures& f) {
  return fmt::format(" tracks={}/{} tracks_started={} tracks_ended={} track_resets={} track_zero_dt={} track_bad={}",
                     f.confirmed_live, f.live, f.started, f.ended, f.resets, f.zero_dt, f.bad_objects);
}

}  // namespace percept::tracking
