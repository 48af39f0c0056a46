#include "render/camera_pipeline.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "camera/head_geometry.hpp"

namespace percept::sim {

Exposure exposure_for(double lux) {
  const double l = std::max(lux, 1.0) / 1000.0;
  Exposure e;
  e.gain = std::pow(1.0 / l, 0.6);
  e.scale = l * e.gain;
  e.red = 1.0 + 0.15 * (1.0 - l);
  e.blue = 1.0 - 0.15 * (1.0 - l);
  return e;
}

namespace {

void motion_blur(cv::Mat& radiance, const Scene& scene, const RenderedFrame& frame, const camera::CameraModel& cam,
                 const Eigen::Isometry3d& c_T_w, double exposure_s) {
  for (const auto& t : frame.objects) {
    const WorldObject& o = scene.objects[static_cast<std::size_t>(t.object)];
    if (o.velocity_cm_s.norm() < 1e-6) continue;
    const Eigen::Vector3d a = o.centre_cm;
    const Eigen::Vector3d b = a + Eigen::Vector3d(o.velocity_cm_s.x(), o.velocity_cm_s.y(), 0) * exposure_s;
    const auto pa = cam.project(c_T_w * a), pb = cam.project(c_T_w * b);
    if (!pa || !pb) continue;
    const Eigen::Vector2d d = *pb - *pa;
    const int len = static_cast<int>(std::lround(d.norm()));
    if (len < 2) continue;
    cv::Mat kernel(2 * len + 1, 2 * len + 1, CV_32F, cv::Scalar(0));
    cv::line(kernel, cv::Point(len, len), cv::Point(len + static_cast<int>(std::lround(d.x())),
                                                    len + static_cast<int>(std::lround(d.y()))),
             cv::Scalar(1.0), 1, cv::LINE_AA);
    kernel /= cv::sum(kernel)[0];
    cv::flip(kernel, kernel, -1);  // filter2D correlates: flipped, the streak trails behind the motion
    const cv::Rect roi = cv::Rect(t.box.x - len, t.box.y - len, t.box.width + 2 * len, t.box.height + 2 * len) &
                         cv::Rect(0, 0, radiance.cols, radiance.rows);
    cv::Mat patch = radiance(roi);
    cv::Mat blurred;
    cv::filter2D(patch, blurred, -1, kernel, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
    blurred.copyTo(patch);
  }
}

}  // namespace

cv::Mat develop(cv::Mat& radiance, const Scene& scene, const RenderedFrame& frame, const camera::CameraModel& cam,
                const Eigen::Isometry3d& w_T_c, const cv::Mat& vignette, const RenderOptions& opt,
                std::uint64_t seed) {
  if (opt.motion_blur) motion_blur(radiance, scene, frame, cam, w_T_c.inverse(), opt.exposure_ms / 1000.0);
  const Exposure e = exposure_for(opt.lux);
  const cv::Vec3f wb(static_cast<float>(e.blue * e.scale), static_cast<float>(e.scale),
                     static_cast<float>(e.red * e.scale));
  // 12-bit gamma table.
  static const std::array<std::uint8_t, 4096> gamma = [] {
    std::array<std::uint8_t, 4096> g{};
    for (int i = 0; i < 4096; ++i) g[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(std::lround(255.0 * std::pow(i / 4095.0, 1 / 2.2)));
    return g;
  }();
  // Noise: sigma(signal) from a table; unit normals from a fixed table of
  // 64 Ki samples indexed by a seeded xorshift (fast, and reproducible).
  static const std::vector<float> normals = [] {
    std::vector<float> v(1u << 16);
    cv::RNG rng(12345);
    for (auto& x : v) x = static_cast<float>(rng.gaussian(1.0));
    return v;
  }();
  std::array<float, 4096> sigma{};
  const double read2 = 0.0035 * 0.0035, shot = 0.0005;
  for (std::size_t i = 0; i < sigma.size(); ++i) {
    sigma[i] = static_cast<float>(e.gain * std::sqrt(read2 + shot * (static_cast<double>(i) / 4095.0) / e.gain));
  }
  std::uint64_t state = seed * 0x9E3779B97F4A7C15ULL + 0x632BE59BD9B4E019ULL;
  const auto next = [&state] {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  cv::Mat out(radiance.size(), CV_8UC3);
  for (int r = 0; r < radiance.rows; ++r) {
    const auto* in = radiance.ptr<cv::Vec3f>(r);
    const auto* vg = vignette.ptr<float>(r);
    auto* o = out.ptr<cv::Vec3b>(r);
    for (int c = 0; c < radiance.cols; ++c) {
      const std::uint64_t bits = opt.noise ? next() : 0;
      for (int ch = 0; ch < 3; ++ch) {
        float v = in[c][ch] * wb[ch] * (opt.vignetting ? vg[c] : 1.0f);
        int q = static_cast<int>(std::clamp(v, 0.0f, 1.0f) * 4095.0f + 0.5f);
        if (opt.noise) {
          v += normals[(bits >> (16 * ch)) & 0xFFFF] * sigma[static_cast<std::size_t>(q)];
          q = static_cast<int>(std::clamp(v, 0.0f, 1.0f) * 4095.0f + 0.5f);
        }
        o[c][ch] = gamma[static_cast<std::size_t>(q)];
      }
    }
  }
  if (opt.jpeg_quality > 0) {
    std::vector<std::uint8_t> buf;
    cv::imencode(".jpg", out, buf, {cv::IMWRITE_JPEG_QUALITY, static_cast<int>(std::clamp<std::uint32_t>(opt.jpeg_quality, 1, 100))});
    out = cv::imdecode(buf, cv::IMREAD_COLOR);
  }
  return out;
}

std::vector<ObjectTruth> ground_truth(const World& world, const Scene& scene, const camera::CameraModel& cam,
                                      const Eigen::Isometry3d& w_T_c, const cv::Mat& ids, const cv::Mat& marker) {
  const int n = static_cast<int>(scene.objects.size());
  std::vector<ObjectTruth> t(static_cast<std::size_t>(n));
  std::vector<int> x0(n, ids.cols), y0(n, ids.rows), x1(n, -1), y1(n, -1);
  std::vector<double> sx(n, 0), sy(n, 0);
  for (int r = 0; r < ids.rows; ++r) {
    const auto* id = ids.ptr<std::int16_t>(r);
    const auto* on_marker = marker.ptr<std::uint8_t>(r);
    for (int c = 0; c < ids.cols; ++c) {
      const int o = id[c];
      if (o < 0) continue;
      auto& ot = t[static_cast<std::size_t>(o)];
      ++ot.visible_pixels;
      ot.marker_pixels += on_marker[c];
      x0[o] = std::min(x0[o], c);
      x1[o] = std::max(x1[o], c);
      y0[o] = std::min(y0[o], r);
      y1[o] = std::max(y1[o], r);
      sx[o] += c;
      sy[o] += r;
    }
  }
  const Eigen::Isometry3d c_T_w = w_T_c.inverse();
  const Eigen::Vector3d eye = w_T_c.translation();
  std::vector<ObjectTruth> out;
  for (int o = 0; o < n; ++o) {
    auto& ot = t[static_cast<std::size_t>(o)];
    if (ot.visible_pixels == 0) continue;
    const WorldObject& wo = scene.objects[static_cast<std::size_t>(o)];
    ot.object = o;
    ot.kind = wo.kind;
    ot.team = wo.team;
    ot.id = wo.id;
    ot.box = cv::Rect(cv::Point(x0[o], y0[o]), cv::Point(x1[o] + 1, y1[o] + 1));
    ot.centroid = {sx[o] / ot.visible_pixels, sy[o] / ot.visible_pixels};
    const Eigen::Vector3d in_robot = world_to_robot(world.self.pose, wo.centre_cm);
    const auto polar = camera::polar_of(in_robot);
    ot.bearing_deg = polar.bearing_deg;
    ot.range_cm = polar.range_cm;
    if (const auto px = cam.project(c_T_w * wo.centre_cm)) ot.centre_px = cv::Point2d(px->x(), px->y());

    // Visible fraction: rays through a grid on a card facing the camera that
    // covers the object; of the rays that meet it, the share whose hit
    // point shows in the image as this object.
    Eigen::Vector3d lo(1e18, 1e18, 1e18), hi(-1e18, -1e18, -1e18);
    for (const auto& b : scene.bodies) {
      if (b.object != o) continue;
      Eigen::Vector3d blo, bhi;
      body_bounds(b, blo, bhi);
      lo = lo.cwiseMin(blo);
      hi = hi.cwiseMax(bhi);
    }
    const Eigen::Vector3d centre = (lo + hi) / 2;
    const double half = (hi - lo).norm() / 2;
    const Eigen::Vector3d view = (centre - eye).normalized();
    Eigen::Vector3d u = view.cross(Eigen::Vector3d::UnitZ());
    if (u.norm() < 1e-6) u = Eigen::Vector3d::UnitX();
    u.normalize();
    const Eigen::Vector3d v = u.cross(view);
    int hits = 0, seen = 0;
    constexpr int kGrid = 24;
    for (int i = 0; i < kGrid; ++i) {
      for (int j = 0; j < kGrid; ++j) {
        const Eigen::Vector3d target = centre + u * half * ((i + 0.5) / kGrid * 2 - 1) + v * half * ((j + 0.5) / kGrid * 2 - 1);
        const Ray ray{eye, (target - eye).normalized()};
        double best = std::numeric_limits<double>::infinity();
        for (const auto& b : scene.bodies) {
          if (b.object != o) continue;
          const auto h = std::visit([&](const auto& s) { return s.intersect(ray); }, b.shape);
          if (h) best = std::min(best, h->t);
        }
        if (!std::isfinite(best)) continue;
        ++hits;
        const auto px = cam.project(c_T_w * (eye + best * ray.dir));
        if (!px) continue;
        const int c = static_cast<int>(std::lround(px->x())), r = static_cast<int>(std::lround(px->y()));
        if (c < 0 || r < 0 || c >= ids.cols || r >= ids.rows) continue;
        seen += ids.at<std::int16_t>(r, c) == o;
      }
    }
    ot.visible_fraction = hits ? static_cast<double>(seen) / hits : 0.0;
    out.push_back(ot);
  }
  return out;
}

}  // namespace percept::sim
