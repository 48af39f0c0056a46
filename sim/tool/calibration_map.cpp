// percept-sim calibration-map: the paper's calibration experiment (seed 000,
// section 5, Fig. 11-12). Objects at the crossings of radii and parallel
// lines drawn on the floor in front of the robot, for each head tilt; the
// training map is a fine grid, the evaluation map the paper's angles
// (-16.5, -8, 0, 8, 16.5 degrees) at 25..55 cm, and the distance map the
// same angles at 20..150 cm. Only what the camera sees whole at a tilt is
// kept. Writes calibration.csv, evaluation.csv and distance.csv in the
// placements format of server/calibration/placement.hpp (and the images
// with --images).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include "camera/head_geometry.hpp"
#include "tool/commands.hpp"
#include "tool/truth_writer.hpp"

namespace percept::sim {

namespace fs = std::filesystem;

namespace {

struct GridPoint {
  double angle_deg, dist_cm;
};

// The map's rows, one per placement seen whole at a tilt, in grid order;
// each tilt's placements are rendered in parallel (settings: threads), each
// from its own seed, so the files do not depend on the number of threads.
// Whether the ball's centre (robot frame) projects inside the image: one
// that does not is not seen whole, whatever the render's noise.
bool centre_in_view(const camera::CameraModel& camera, const camera::HeadGeometry& head, double tilt_deg,
                    const Eigen::Vector3d& centre) {
  const auto px = camera::robot_to_pixel(camera, head.camera_in_robot(0, tilt_deg), centre);
  const auto& k = camera.intrinsics();
  return px && px->x() >= 0 && px->y() >= 0 && px->x() <= k.width_px - 1 && px->y() <= k.height_px - 1;
}

int write_map(const SimSettings& s, const CommandOptions& o, const std::string& name, const std::vector<GridPoint>& grid) {
  const camera::CameraModel camera(s.intrinsics());
  const fs::path root(o.out);
  if (o.images) fs::create_directories(root / name);
  std::ofstream csv(root / (name + ".csv"));
  csv << "tilt_deg,pan_deg,angle_deg,dist_cm,centroid_x_px,centroid_y_px,box_x_px,box_y_px,box_w_px,box_h_px,"
         "visible_fraction,image\n";
  const Renderer renderer = s.renderer();
  RenderOptions opt = s.render;
  opt.threads = 1;  // each placement on one thread, placements side by side
  int kept = 0;
  std::uint64_t n = 0;  // placements rendered before this tilt: their seeds
  std::vector<std::string> lines(grid.size());
  for (double tilt : o.tilts) {
    cv::parallel_for_(cv::Range(0, static_cast<int>(grid.size())), [&](const cv::Range& range) {
      for (int k = range.start; k < range.end; ++k) {
        const GridPoint& g = grid[static_cast<std::size_t>(k)];
        std::string& line = lines[static_cast<std::size_t>(k)];
        line.clear();
        World w;  // an empty field: our robot, the ball on the map, nothing else
        w.field = s.field;
        w.self.pose = {-120, 0, 0};
        w.self.pan_deg = 0;
        w.self.tilt_deg = tilt;
        const double a = g.angle_deg * M_PI / 180;
        const Eigen::Vector3d at(g.dist_cm * std::cos(a), g.dist_cm * std::sin(a), s.field.ball_radius_cm);
        if (!centre_in_view(camera, s.head, tilt, at)) continue;  // cannot be seen whole: no need to render it
        const Eigen::Vector3d p = robot_to_world(w.self.pose, {at.x(), at.y(), 0});
        w.ball.pos_cm = {p.x(), p.y()};
        const RenderedFrame f = renderer.render(w, opt, static_cast<std::uint64_t>(s.seed) * 7919 + n + static_cast<std::uint64_t>(k));
        const ObjectTruth* ball = nullptr;
        for (const auto& t : f.objects) {
          if (t.kind == Kind::kBall) ball = &t;
        }
        if (!ball || ball->visible_fraction < 0.99) continue;  // not seen whole at this tilt
        char image[64] = "";
        if (o.images) {
          std::snprintf(image, sizeof image, "%s/tilt%02.0f_a%+05.1f_d%04.1f.png", name.c_str(), tilt, g.angle_deg, g.dist_cm);
          cv::imwrite((root / image).string(), f.image);
        }
        char text[256];
        std::snprintf(text, sizeof text, "%.0f,0,%.2f,%.2f,%.3f,%.3f,%d,%d,%d,%d,%.4f,%s\n", tilt, g.angle_deg, g.dist_cm,
                      ball->centroid.x, ball->centroid.y, ball->box.x, ball->box.y, ball->box.width, ball->box.height,
                      ball->visible_fraction, image);
        line = text;
      }
    }, static_cast<int>(std::max<std::uint32_t>(1, s.threads)));
    n += grid.size();
    for (const auto& line : lines) {
      csv << line;
      kept += !line.empty();
    }
    std::fprintf(stderr, "\rcalibration-map %s: tilt %.0f done", name.c_str(), tilt);
  }
  std::fprintf(stderr, "\ncalibration-map %s: %d of %zu placements seen whole\n", name.c_str(), kept,
               grid.size() * o.tilts.size());
  return kept;
}

}  // namespace

int run_calibration_map(const SimSettings& s, const CommandOptions& o) {
  fs::create_directories(o.out);
  std::vector<GridPoint> training, evaluation;
  std::vector<GridPoint> distance;
  for (double a = -24; a <= 24.001; a += 3) {
    for (double d = 15; d <= 70.001; d += 2.5) training.push_back({a, d});
    for (double d = 75; d <= 150.001; d += 5) training.push_back({a, d});
  }
  for (double a : {-16.5, -8.0, 0.0, 8.0, 16.5}) {
    for (double d = 25; d <= 55.001; d += 5) evaluation.push_back({a, d});
    for (double d = 20; d <= 150.001; d += 10) distance.push_back({a, d});
  }
  write_map(s, o, "calibration", training);
  write_map(s, o, "evaluation", evaluation);
  write_map(s, o, "distance", distance);
  return 0;
}

}  // namespace percept::sim
