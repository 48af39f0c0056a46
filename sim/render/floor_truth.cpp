#include "render/floor_truth.hpp"

#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace percept::sim {
namespace {

// A cell is under a footprint that covers this share of it, or holds its centre.
constexpr double kFootprintShare = 0.02;

// A body's footprint on the floor (z = 0, world frame): its outline and its centre.
struct Footprint {
  std::vector<Eigen::Vector3d> outline;
  Eigen::Vector3d centre;
};

std::optional<Footprint> footprint_of(const Body& b) {
  Footprint f;
  const auto disc = [&](Eigen::Vector2d c, double r) {
    f.centre = {c.x(), c.y(), 0};
    for (int k = 0; k < 32; ++k) f.outline.emplace_back(c.x() + r * std::cos(k * M_PI / 16), c.y() + r * std::sin(k * M_PI / 16), 0);
  };
  if (const auto* s = std::get_if<Sphere>(&b.shape)) disc(s->centre.head<2>(), 0.5 * s->radius);  // not the floor it overhangs, seen beside it
  else if (const auto* c = std::get_if<Cylinder>(&b.shape)) disc(c->axis_xy, c->radius);
  else if (const auto* x = std::get_if<Box>(&b.shape)) {
    f.centre = {(x->lo.x() + x->hi.x()) / 2, (x->lo.y() + x->hi.y()) / 2, 0};
    for (int k = 0; k < 32; ++k) {  // round the rectangle, 8 points a side
      const double a = (k % 8) / 8.0;
      const int side = k / 8;
      const double px = side == 0 ? x->lo.x() + a * (x->hi.x() - x->lo.x()) : side == 1 ? x->hi.x()
                        : side == 2 ? x->hi.x() - a * (x->hi.x() - x->lo.x()) : x->lo.x();
      const double py = side == 0 ? x->lo.y() : side == 1 ? x->lo.y() + a * (x->hi.y() - x->lo.y())
                        : side == 2 ? x->hi.y() : x->hi.y() - a * (x->hi.y() - x->lo.y());
      f.outline.emplace_back(px, py, 0);
    }
  } else {
    return std::nullopt;
  }
  return f;
}

// Pixel of a world floor point, if in front of the camera and not so far
// off-axis that the lens polynomial folds back.
std::optional<cv::Point> pixel_of(const Renderer& renderer, const Eigen::Isometry3d& c_T_w, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = c_T_w * p;
  if (q.z() <= 1.0 || (q.x() * q.x() + q.y() * q.y()) > 0.8 * q.z() * q.z()) return std::nullopt;
  const auto px = renderer.camera().project(q);
  if (!px) return std::nullopt;
  return cv::Point(static_cast<int>(std::lround(px->x())), static_cast<int>(std::lround(px->y())));
}

}  // namespace

FloorCellTruth floor_cell_truth(const Renderer& renderer, const World& world, const RenderedFrame& frame,
                                const grid::CellGrid& grid) {
  FloorCellTruth t;
  t.rows = grid.rows();
  t.cols = grid.cols();
  t.clear.assign(static_cast<std::size_t>(grid.count()), 0.f);
  t.footprint.assign(static_cast<std::size_t>(grid.count()), 0);
  for (int r = 0; r < grid.rows(); ++r) {
    for (int c = 0; c < grid.cols(); ++c) {
      const cv::Rect cell = grid.cell(r, c);
      t.clear[static_cast<std::size_t>(r * grid.cols() + c)] =
          static_cast<float>(cv::countNonZero(frame.floor(cell))) / static_cast<float>(cell.area());
    }
  }
  const Eigen::Isometry3d c_T_w = renderer.camera_in_world(world).inverse();
  cv::Mat under(grid.image(), CV_8U, cv::Scalar(0));
  for (const auto& b : world.scene().bodies) {
    if (b.object < 0) continue;
    const auto f = footprint_of(b);
    if (!f) continue;
    std::vector<cv::Point> poly;
    for (const auto& p : f->outline) {
      if (const auto px = pixel_of(renderer, c_T_w, p)) poly.push_back(*px);
    }
    if (poly.size() == f->outline.size()) cv::fillConvexPoly(under, poly, cv::Scalar(1));
    else for (const auto& px : poly) cv::circle(under, px, 1, cv::Scalar(1), cv::FILLED);  // cut by the view: its visible points
    if (const auto px = pixel_of(renderer, c_T_w, f->centre)) {
      if (const auto i = grid.cell_of({static_cast<double>(px->x), static_cast<double>(px->y)})) t.footprint[static_cast<std::size_t>(*i)] = 1;
    }
  }
  for (int i = 0; i < grid.count(); ++i) {
    const cv::Rect cell = grid.cell(i / grid.cols(), i % grid.cols());
    if (cv::countNonZero(under(cell)) >= kFootprintShare * cell.area()) t.footprint[static_cast<std::size_t>(i)] = 1;
  }
  return t;
}

}  // namespace percept::sim
