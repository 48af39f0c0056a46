#include "render/floor_texture.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace percept::sim {
namespace {

// Smooth noise in 0..1: random values on a coarse grid, blown up with cubic
// interpolation.
cv::Mat value_noise(cv::Size size, double cell_px, cv::RNG& rng) {
  const cv::Size coarse(std::max(2, static_cast<int>(size.width / cell_px) + 2),
                        std::max(2, static_cast<int>(size.height / cell_px) + 2));
  cv::Mat c(coarse, CV_32F);
  rng.fill(c, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::Mat out;
  cv::resize(c, out, size, 0, 0, cv::INTER_CUBIC);
  return out;
}

}  // namespace

FloorTexture::FloorTexture(const FieldSpec& f, std::uint64_t seed) {
  const double X = f.length_cm / 2 + f.border_cm, Y = f.width_cm / 2 + f.border_cm;
  x0_ = -X;
  y0_ = -Y;
  const cv::Size size(static_cast<int>(2 * X / kCmPerTexel), static_cast<int>(2 * Y / kCmPerTexel));
  cv::RNG rng(seed);

  // Carpet: a mottled green, darker and lighter patches plus fine fibre noise.
  const cv::Mat mottle = value_noise(size, 60, rng), patches = value_noise(size, 12, rng);
  cv::Mat fibre(size, CV_32F);
  rng.fill(fibre, cv::RNG::NORMAL, 0.0, 1.0);
  cv::GaussianBlur(fibre, fibre, cv::Size(3, 3), 0.7);

  // Lines, drawn at texel resolution (antialiased), then worn.
  cv::Mat lines(size, CV_8U, cv::Scalar(0));
  const auto px = [&](double x, double y) {
    return cv::Point(static_cast<int>(std::lround((x - x0_) / kCmPerTexel * 16)),
                     static_cast<int>(std::lround((Y - y) / kCmPerTexel * 16)));  // rows grow toward -y
  };
  const int thick = std::max(1, static_cast<int>(std::lround(f.line_width_cm / kCmPerTexel)));
  const double L = f.length_cm / 2, W = f.width_cm / 2;
  const auto seg = [&](double xa, double ya, double xb, double yb) {
    cv::line(lines, px(xa, ya), px(xb, yb), cv::Scalar(255), thick, cv::LINE_AA, 4);
  };
  seg(-L, -W, L, -W);
  seg(-L, W, L, W);
  seg(-L, -W, -L, W);
  seg(L, -W, L, W);
  seg(0, -W, 0, W);
  cv::circle(lines, px(0, 0), static_cast<int>(f.centre_radius_cm / kCmPerTexel * 16), cv::Scalar(255), thick,
             cv::LINE_AA, 4);
  cv::circle(lines, px(0, 0), static_cast<int>(1.5 / kCmPerTexel * 16), cv::Scalar(255), cv::FILLED, cv::LINE_AA, 4);
  const double da = 50, dw = f.goal_width_cm / 2 + 25;  // defence areas
  for (int s : {-1, 1}) {
    seg(s * L, -dw, s * (L - da), -dw);
    seg(s * (L - da), -dw, s * (L - da), dw);
    seg(s * (L - da), dw, s * L, dw);
  }
  const cv::Mat wear = value_noise(size, 8, rng);

  tex_.create(size, CV_32FC3);
  for (int r = 0; r < size.height; ++r) {
    auto* out = tex_.ptr<cv::Vec3f>(r);
    const auto* m = mottle.ptr<float>(r);
    const auto* p = patches.ptr<float>(r);
    const auto* fb = fibre.ptr<float>(r);
    const auto* ln = lines.ptr<std::uint8_t>(r);
    const auto* w = wear.ptr<float>(r);
    for (int c = 0; c < size.width; ++c) {
      const float v = 0.82f + 0.22f * m[c] + 0.08f * p[c] + 0.05f * fb[c];
      const cv::Vec3f carpet(0.09f * v, 0.36f * v, 0.11f * v);  // BGR
      const float line = ln[c] / 255.0f * (w[c] > 0.8f ? 0.55f : 1.0f);  // worn patches
      const cv::Vec3f paint(0.80f, 0.82f, 0.82f);
      out[c] = carpet * (1 - line) + paint * line * (0.93f + 0.07f * p[c]);
    }
  }
}

cv::Vec3f FloorTexture::at(double x, double y) const {
  // Texel (i, j) is drawn with its centre at (x0 + i k, Y - j k): no half-texel shift.
  const double u = (x - x0_) / kCmPerTexel;
  const double v = (-y - y0_) / kCmPerTexel;
  const int iu = static_cast<int>(std::floor(u)), iv = static_cast<int>(std::floor(v));
  if (iu < 0 || iv < 0 || iu + 1 >= tex_.cols || iv + 1 >= tex_.rows) return {0.33f, 0.34f, 0.35f};  // concrete
  const float fu = static_cast<float>(u - iu), fv = static_cast<float>(v - iv);
  const auto* r0 = tex_.ptr<cv::Vec3f>(iv) + iu;
  const auto* r1 = tex_.ptr<cv::Vec3f>(iv + 1) + iu;
  return (r0[0] * (1 - fu) + r0[1] * fu) * (1 - fv) + (r1[0] * (1 - fu) + r1[1] * fu) * fv;
}

}  // namespace percept::sim
