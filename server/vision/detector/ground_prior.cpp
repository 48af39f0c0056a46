#include "vision/detector/ground_prior.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "camera/head_geometry.hpp"
#include "settings/choice.hpp"

namespace percept::vision {

Shape parse_shape(const std::string& n) {
  return settings::parse_choice<Shape>(n, {{"box", Shape::kBox}, {"sphere", Shape::kSphere}}, "shape");
}

namespace {

struct Span {
  double top, bottom;  // image rows
};

// The rows a box-profile object standing at `floor` spans.
std::optional<Span> box_span(const camera::CameraModel& cam, const Eigen::Isometry3d& pose, const Eigen::Vector3d& floor,
                             double size) {
  Eigen::Vector3d away(floor.x() - pose.translation().x(), floor.y() - pose.translation().y(), 0);
  if (away.norm() < 1e-9) return std::nullopt;
  away.normalize();
  const auto bottom = camera::robot_to_pixel(cam, pose, floor);
  const auto top = camera::robot_to_pixel(cam, pose, floor + size * away + Eigen::Vector3d(0, 0, size));
  if (!bottom || !top) return std::nullopt;
  return Span{top->y(), bottom->y()};
}

// The rows the silhouette of a sphere of radius r touching the floor at
// `floor` spans: the two rays tangent to it in the vertical plane of the
// ray to its centre.
std::optional<Span> sphere_span(const camera::CameraModel& cam, const Eigen::Isometry3d& pose, const Eigen::Vector3d& floor,
                                double r) {
  const Eigen::Vector3d o = pose.translation();
  const Eigen::Vector3d d = floor + Eigen::Vector3d(0, 0, r) - o;
  const double dist = d.norm();
  if (dist <= r * 1.0001) return std::nullopt;
  const Eigen::Vector3d c = d / dist;
  Eigen::Vector3d axis = c.cross(Eigen::Vector3d::UnitZ());
  if (axis.norm() < 1e-9) return std::nullopt;
  axis.normalize();
  const double a = std::asin(r / dist);
  const Eigen::Vector3d side = axis.cross(c);
  const auto p1 = camera::robot_to_pixel(cam, pose, o + dist * (c * std::cos(a) + side * std::sin(a)));
  const auto p2 = camera::robot_to_pixel(cam, pose, o + dist * (c * std::cos(a) - side * std::sin(a)));
  if (!p1 || !p2) return std::nullopt;
  return Span{std::min(p1->y(), p2->y()), std::max(p1->y(), p2->y())};
}

std::optional<Span> span_from(const camera::CameraModel& cam, const Eigen::Isometry3d& pose,
                              const std::optional<Eigen::Vector3d>& floor, const Profile& p) {
  if (!floor) return std::nullopt;
  return p.shape == Shape::kBox ? box_span(cam, pose, *floor, p.size_cm) : sphere_span(cam, pose, *floor, p.size_cm / 2);
}

std::optional<Span> span_at(const camera::CameraModel& cam, const Eigen::Isometry3d& pose, double u, double contact_row,
                            const Profile& p) {
  return span_from(cam, pose, camera::pixel_to_plane(cam, pose, {u, contact_row}), p);
}

// `row` rounded half away from zero, as std::lround, inline: a library
// call per row was half of window_rows' time (run once per scale and model).
long nearest_row(double row) { return static_cast<long>(row < 0 ? row - 0.5 : row + 0.5); }

// Rows below the image too: the bottoms of objects the image edge cuts.
int table_rows(const camera::Intrinsics& k) { return k.height_px + k.height_px / 2; }

}  // namespace

FloorSamples::FloorSamples(const camera::CameraModel& camera, const Eigen::Isometry3d& robot_T_camera)
    : pose_(robot_T_camera) {
  const auto& k = camera.intrinsics();
  const int table = table_rows(k);
  for (double u : {0.0, k.cx_px, k.width_px - 1.0}) {
    Column& c = columns_.emplace_back();
    for (double v = -0.5 * k.height_px; v < table + 0.5 * k.height_px; v += 8) {
      c.push_back(camera::pixel_to_plane(camera, robot_T_camera, {u, v}));
    }
  }
}

GroundPrior::GroundPrior(const camera::CameraModel& camera, const Eigen::Isometry3d& robot_T_camera, const Profile& profile)
    : GroundPrior(camera, profile, FloorSamples(camera, robot_T_camera)) {}

GroundPrior::GroundPrior(const camera::CameraModel& camera, const Profile& profile, const FloorSamples& floor) {
  const auto& k = camera.intrinsics();
  image_rows_ = k.height_px;
  const int table = table_rows(k);
  lo_.assign(static_cast<std::size_t>(table), -1);
  hi_.assign(static_cast<std::size_t>(table), -1);
  if (profile.size_cm <= 0) return;
  for (const auto& column : floor.columns()) {
    // Objects standing on the floor along this column, nearer and nearer:
    // (box bottom, box height), then read off at every bottom row.
    std::vector<std::pair<double, double>> seen;
    for (const auto& point : column) {
      const auto s = span_from(camera, floor.pose(), point, profile);
      if (s && s->bottom > s->top) seen.emplace_back(s->bottom, s->bottom - s->top);
    }
    for (std::size_t i = 1; i < seen.size(); ++i) {
      const auto [b0, h0] = seen[i - 1];
      const auto [b1, h1] = seen[i];
      if (b1 <= b0) continue;
      for (int row = static_cast<int>(std::ceil(b0)); row < b1 && row < table; ++row) {
        if (row < 0) continue;
        const double h = h0 + (h1 - h0) * (row - b0) / (b1 - b0);
        auto& lo = lo_[static_cast<std::size_t>(row)];
        auto& hi = hi_[static_cast<std::size_t>(row)];
        lo = lo < 0 ? h : std::min(lo, h);
        hi = std::max(hi, h);
      }
    }
  }
}

std::optional<std::pair<double, double>> GroundPrior::height_range(double bottom_row) const {
  const long v = nearest_row(bottom_row);
  if (v < 0 || v >= static_cast<long>(lo_.size()) || lo_[static_cast<std::size_t>(v)] < 0) return std::nullopt;
  return std::make_pair(lo_[static_cast<std::size_t>(v)], hi_[static_cast<std::size_t>(v)]);
}

std::vector<std::pair<int, int>> GroundPrior::window_rows(double window_px, double object_px, double tolerance,
                                                         int reach_px) const {
  std::vector<std::pair<int, int>> out;
  const int last_top = image_rows_ + reach_px - static_cast<int>(std::ceil(window_px));
  const double below = (window_px + object_px) / 2 - 1;  // from a window's top to its object's bottom row
  for (int y = -reach_px; y <= last_top; ++y) {
    const auto r = height_range(y + below);
    if (!r || object_px < r->first / (1 + tolerance) || object_px > r->second * (1 + tolerance)) continue;
    if (!out.empty() && out.back().second == y - 1) {
      out.back().second = y;
    } else {
      out.emplace_back(y, y);
    }
  }
  return out;
}

std::optional<double> GroundPrior::fit_size(Shape shape, const camera::CameraModel& cam, const Eigen::Isometry3d& pose,
                                            const cv::Rect& box) {
  const double u = box.x + box.width / 2.0, bottom = box.y + box.height - 1.0;
  // The predicted box height of an object of `size` whose box bottom is on
  // the box's bottom row: the contact row (above the box bottom: a sphere
  // hangs over its contact point) found by bisection.
  const auto height = [&](double size) -> std::optional<double> {
    const Profile p{shape, size};
    double lo = bottom - 0.5 * cam.intrinsics().height_px, hi = bottom;
    std::optional<Span> at;
    for (int i = 0; i < 40; ++i) {
      const double mid = (lo + hi) / 2;
      const auto s = span_at(cam, pose, u, mid, p);
      if (!s) {
        lo = mid;  // above the horizon: nearer
        continue;
      }
      at = s;
      (s->bottom < bottom ? lo : hi) = mid;
    }
    if (!at || std::abs(at->bottom - bottom) > 1.0) return std::nullopt;
    return at->bottom - at->top;
  };
  double lo = 0.2, hi = 60;
  const auto h_lo = height(lo), h_hi = height(hi);
  if (!h_lo || !h_hi || box.height < *h_lo || box.height > *h_hi) return std::nullopt;
  for (int i = 0; i < 40; ++i) {
    const double mid = std::sqrt(lo * hi);
    const auto h = height(mid);
    if (!h) return std::nullopt;
    (*h < box.height ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

}  // namespace percept::vision
