#include "tracking/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "tracking/assignment.hpp"

namespace percept::tracking {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

Eigen::Matrix2d rotation(double deg) { return Eigen::Rotation2Dd(deg * kDegToRad).toRotationMatrix(); }

}  // namespace

Detection detection_at(TrackClass cls, double bearing_deg, double range_cm, const TrackingConfig& c) {
  const double th = bearing_deg * kDegToRad;
  Detection d;
  d.cls = cls;
  d.position_cm = {range_cm * std::cos(th), range_cm * std::sin(th)};
  // Polar noise to the plane through the Jacobian of (r, theta) -> (x, y).
  Eigen::Matrix2d j;
  j << std::cos(th), -range_cm * std::sin(th), std::sin(th), range_cm * std::cos(th);
  const double sr = c.range_sigma_cm + c.range_sigma_frac * range_cm, st = c.bearing_sigma_deg * kDegToRad;
  d.covariance = j * Eigen::Vector2d(sr * sr, st * st).asDiagonal() * j.transpose();
  // A floor on the noise keeps the covariance invertible at range 0.
  d.covariance += Eigen::Matrix2d::Identity() * 1e-6;
  return d;
}

Tracker::Tracker(const TrackingConfig& config) : config_(config) {}

Track* Tracker::find(std::uint32_t id) {
  const auto it = std::find_if(tracks_.begin(), tracks_.end(), [id](const Track& t) { return t.id == id; });
  return it == tracks_.end() ? nullptr : &*it;
}

// The robot moved from `from` to `to`: a point p of the old robot frame is
// R(-h_to) (R(h_from) p + t_from - t_to) in the new one.
void Tracker::take_out_own_motion(const capture::FieldPose& from, const capture::FieldPose& to) {
  const Eigen::Matrix2d r = rotation(from.heading_deg - to.heading_deg);
  const Eigen::Vector2d t = rotation(-to.heading_deg) * Eigen::Vector2d(from.x_cm - to.x_cm, from.y_cm - to.y_cm);
  for (auto& track : tracks_) {
    track.filter.transform(r, t);
    track.sighting.floor_cm = r * track.sighting.floor_cm + t;
  }
}

// Time and the robot's own motion up to this frame.
void Tracker::advance(Micros t_us, const std::optional<capture::FieldPose>& pose) {
  if (last_t_us_ && t_us < *last_t_us_) {
    ++counts_.resets;
    counts_.ended += tracks_.size();
    tracks_.clear();
    last_t_us_.reset();
  }
  end_lost(t_us);
  if (last_pose_ && pose) take_out_own_motion(*last_pose_, *pose);
  const double dt = last_t_us_ ? static_cast<double>(t_us - *last_t_us_) / 1e6 : 0.0;
  if (last_t_us_ && dt == 0) ++counts_.zero_dt;
  for (auto& track : tracks_) track.filter.predict(dt, config_.accel_sigma_cm_s2);
  last_t_us_ = t_us;
  last_pose_ = pose;
}

// Tracks unseen longer than max_coast_s end before they could take a
// detection their grown uncertainty would let through.
void Tracker::end_lost(Micros t_us) {
  const auto lost = [&](const Track& t) {
    return static_cast<double>(t_us - t.last_seen_us) / 1e6 > config_.max_coast_s;
  };
  const auto gone = std::remove_if(tracks_.begin(), tracks_.end(), lost);
  counts_.ended += static_cast<std::uint64_t>(tracks_.end() - gone);
  tracks_.erase(gone, tracks_.end());
}

std::vector<int> Tracker::associate(const std::vector<Detection>& detections) const {
  Eigen::MatrixXd cost(tracks_.size(), detections.size());
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    for (std::size_t d = 0; d < detections.size(); ++d) {
      const bool same = tracks_[t].cls == detections[d].cls;
      cost(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>(d)) =
          same ? tracks_[t].filter.distance2(detections[d].position_cm, detections[d].covariance)
               : config_.gate_chi2;  // never joined
    }
  }
  return assign(cost, config_.gate_chi2);
}

std::vector<std::uint32_t> Tracker::step(Micros t_us, const std::optional<capture::FieldPose>& pose,
                                         const std::vector<Detection>& detections, const InView& in_view) {
  advance(t_us, pose);
  const std::vector<int> match = associate(detections);
  std::vector<std::uint32_t> out(detections.size(), 0);
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    Track& track = tracks_[t];
    ++track.age_frames;
    if (match[t] < 0) {
      if (!in_view || in_view(track)) ++track.misses;
      continue;
    }
    const Detection& d = detections[static_cast<std::size_t>(match[t])];
    track.filter.update(d.position_cm, d.covariance);
    track.misses = 0;
    track.last_seen_us = t_us;
    if (++track.hits >= config_.confirm_hits && !track.confirmed) {
      track.confirmed = true;
      ++counts_.confirmed;
    }
    out[static_cast<std::size_t>(match[t])] = track.id;
  }
  const auto ended = [&](const Track& t) {
    return t.misses >= (t.confirmed ? config_.end_misses : config_.tentative_end_misses);
  };
  const auto gone = std::remove_if(tracks_.begin(), tracks_.end(), ended);
  counts_.ended += static_cast<std::uint64_t>(tracks_.end() - gone);
  tracks_.erase(gone, tracks_.end());
  for (std::size_t d = 0; d < detections.size(); ++d) {
    if (out[d] != 0) continue;
    const Detection& det = detections[d];
    tracks_.emplace_back(next_id_++, det.cls,
                         ConstantVelocityFilter(det.position_cm, det.covariance, config_.init_speed_sigma_cm_s));
    tracks_.back().last_seen_us = t_us;
    tracks_.back().confirmed = config_.confirm_hits <= 1;
    counts_.confirmed += tracks_.back().confirmed ? 1 : 0;
    ++counts_.started;
    out[d] = tracks_.back().id;
  }
  return out;
}

}  // namespace percept::tracking
