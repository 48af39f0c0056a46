#include "freespace/floor_capture.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <cmath>

#include <fmt/format.h>

#include "freespace/paint_check.hpp"
#include "freespace/sad.hpp"

namespace percept::freespace {
namespace {

float quantile_of(std::vector<float> v, double q) {
  if (v.empty()) return 0;
  const auto at = v.begin() + static_cast<std::ptrdiff_t>(std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size()))));
  std::nth_element(v.begin(), at, v.end());
  return *at;
}

float median(std::vector<float> v) { return quantile_of(std::move(v), 0.5); }

cv::Mat median_patch(const std::vector<cv::Mat>& images, const cv::Rect& patch) {
  cv::Mat out(patch.size(), CV_8UC3);
  std::vector<std::uint8_t> v(images.size());
  const int bytes = patch.width * 3;
  for (int y = 0; y < patch.height; ++y) {
    std::uint8_t* o = out.ptr(y);
    for (int i = 0; i < bytes; ++i) {
      for (std::size_t k = 0; k < images.size(); ++k) v[k] = images[k].ptr(patch.y + y)[patch.x * 3 + i];
      std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
      o[i] = v[v.size() / 2];
    }
  }
  return out;
}

std::vector<double> terms(double u, double v, int degree) {
  std::vector<double> t;
  for (int i = 0; i <= degree; ++i) {
    for (int j = 0; i + j <= degree; ++j) t.push_back(std::pow(u, i) * std::pow(v, j));
  }
  return t;
}

}  // namespace

cv::Rect template_patch(const grid::CellGrid& grid, int row) {
  const cv::Size c = grid.cell_size();
  return {(grid.image().width - c.width) / 2, grid.cell(row, 0).y, c.width, c.height};
}

std::vector<bool> rows_with_floor(const camera::CameraModel& camera, const camera::HeadGeometry& head,
                                  const grid::CellGrid& grid, double pan_deg, double tilt_deg, double max_range_cm) {
  const Eigen::Isometry3d r_T_c = head.camera_in_robot(pan_deg, tilt_deg);
  std::vector<bool> out(static_cast<std::size_t>(grid.rows()));
  for (int r = 0; r < grid.rows(); ++r) {
    const cv::Rect p = template_patch(grid, r);
    bool near = true;
    for (int x : {p.x, p.x + p.width}) {
      const auto q = camera::pixel_to_plane(camera, r_T_c, {static_cast<double>(x), static_cast<double>(p.y)});
      near = near && q && std::hypot(q->x(), q->y()) <= max_range_cm;
    }
    out[static_cast<std::size_t>(r)] = near;
  }
  return out;
}

cv::Mat fit_polynomial(const cv::Mat& values, const cv::Mat& use, int degree) {
  const int rows = values.rows, cols = values.cols;
  const auto uv = [&](int r, int c) {
    return std::pair{(c + 0.5) / cols * 2 - 1, (r + 0.5) / rows * 2 - 1};
  };
  const int n_terms = static_cast<int>(terms(0, 0, degree).size());
  cv::Mat out = cv::Mat::zeros(rows, cols, CV_32F);
  if (degree <= 0 || cv::countNonZero(use) < 2 * n_terms) {
    values.copyTo(out, use);
    return out;
  }
  cv::Mat A(0, n_terms, CV_64F), b(0, 1, CV_64F);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (!use.at<std::uint8_t>(r, c)) continue;
      const auto [u, v] = uv(r, c);
      const std::vector<double> t = terms(u, v, degree);
      A.push_back(cv::Mat(t).t());
      b.push_back(static_cast<double>(values.at<float>(r, c)));
    }
  }
  cv::Mat x;
  cv::solve(A, b, x, cv::DECOMP_SVD);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (!use.at<std::uint8_t>(r, c)) continue;
      const auto [u, v] = uv(r, c);
      const std::vector<double> t = terms(u, v, degree);
      out.at<float>(r, c) = static_cast<float>(cv::Mat(t).dot(x));
    }
  }
  return out;
}

namespace {

// Pixels of clear floor that match the carpet's template badly are paint:
// their colour over the cell's carpet colour, per channel, for each one.
void collect_paint(const cv::Mat& cell, const cv::Mat& templ, const cv::Vec3f& carpet, std::vector<float> (&ratios)[3],
                   std::size_t& seen) {
  std::vector<float> d;
  d.reserve(cell.total());
  for (int y = 0; y < cell.rows; ++y) {
    const cv::Vec3b* a = cell.ptr<cv::Vec3b>(y);
    const cv::Vec3b* b = templ.ptr<cv::Vec3b>(y);
    for (int x = 0; x < cell.cols; ++x) {
      d.push_back(static_cast<float>(std::abs(a[x][0] - b[x][0]) + std::abs(a[x][1] - b[x][1]) + std::abs(a[x][2] - b[x][2])));
    }
  }
  const float typical = std::max(3.f, median(d)), cut = 6 * typical;
  seen += d.size();
  for (int y = 0, i = 0; y < cell.rows; ++y) {
    const cv::Vec3b* a = cell.ptr<cv::Vec3b>(y);
    for (int x = 0; x < cell.cols; ++x, ++i) {
      if (d[static_cast<std::size_t>(i)] <= cut) continue;
      for (int k = 0; k < 3; ++k) ratios[k].push_back(a[x][k] / std::max(1.f, carpet[k]));
    }
  }
}

}  // namespace

namespace {

// How often each byte's distance from the floor box (template to paint) occurs.
void box_histogram(const cv::Mat& cell, const cv::Mat& templ, const std::optional<cv::Vec3b>& paint,
                   std::array<std::uint64_t, 256>& h) {
  const int bytes = cell.cols * 3;
  for (int y = 0; y < cell.rows; ++y) {
    const std::uint8_t* a = cell.ptr(y);
    const std::uint8_t* t = templ.ptr(y);
    for (int i = 0; i < bytes; ++i) {
      const int p = paint ? (*paint)[i % 3] : t[i], lo = std::min<int>(t[i], p), hi = std::max<int>(t[i], p);
      ++h[static_cast<std::size_t>(a[i] < lo ? lo - a[i] : a[i] > hi ? a[i] - hi : 0)];
    }
  }
}

float quantile(const std::array<std::uint64_t, 256>& h, double q) {
  std::uint64_t all = 0, run = 0;
  for (auto n : h) all += n;
  for (std::size_t i = 0; i < h.size(); ++i) {
    run += h[i];
    if (static_cast<double>(run) >= q * static_cast<double>(all)) return static_cast<float>(i);
  }
  return 255;
}

// The paint-fit residual clear floor exceeds 1 time in 1000, over every cell.
float paint_cut(const std::vector<cv::Mat>& images, const grid::CellGrid& grid, const FloorBank& b) {
  std::array<std::uint64_t, 256> hist{};
  for (int r = 0; r < grid.rows(); ++r) {
    if (!b.row_has_floor(r)) continue;
    for (int c = 0; c < grid.cols(); ++c) {
      const cv::Vec3f carpet = b.colour.at<cv::Vec3f>(r, c);
      const PaintFit fit(carpet, b.paint.mul(carpet));
      for (const auto& im : images) {
        const cv::Mat cell = im(grid.cell(r, c));
        for (int y = 0; y < cell.rows; y += 3) {
          for (int x = 0; x < cell.cols; x += 3) {
            ++hist[static_cast<std::size_t>(std::min(255.f, fit.residual(cell.at<cv::Vec3b>(y, x))))];
          }
        }
      }
    }
  }
  return quantile(hist, 0.999);
}

}  // namespace

namespace {

std::optional<ParseError> check_input(const CaptureInput& in, const grid::CellGrid& grid) {
  if (in.images.empty()) return ParseError{"no_images", "floor capture: no image of clear floor", 0};
  for (const auto& im : in.images) {
    if (im.type() != CV_8UC3 || im.size() != grid.image()) {
      return ParseError{"bad_image", fmt::format("floor capture: an image is not {}x{} BGR", grid.image().width,
                                                 grid.image().height), 0};
    }
  }
  if (static_cast<int>(in.row_has_floor.size()) != grid.rows() ||
      std::none_of(in.row_has_floor.begin(), in.row_has_floor.end(), [](bool b) { return b; })) {
    return ParseError{"no_floor", "floor capture: no grid row shows floor within range at this tilt", 0};
  }
  return std::nullopt;
}

// The templates, each cell's colour and the lines' paint.
void capture_appearance(const CaptureInput& in, const grid::CellGrid& grid, FloorBank& b) {
  b.templates.resize(static_cast<std::size_t>(grid.rows()));
  b.colour = cv::Mat::zeros(grid.rows(), grid.cols(), CV_32FC3);
  std::vector<float> paint[3];
  std::size_t seen = 0;
  for (int r = 0; r < grid.rows(); ++r) {
    if (!in.row_has_floor[static_cast<std::size_t>(r)]) continue;
    b.templates[static_cast<std::size_t>(r)] = median_patch(in.images, template_patch(grid, r));
    for (int c = 0; c < grid.cols(); ++c) {
      std::vector<float> channel[3];
      for (const auto& im : in.images) {
        const cv::Scalar m = cv::mean(im(grid.cell(r, c)));
        for (int k = 0; k < 3; ++k) channel[k].push_back(static_cast<float>(m[k]));
      }
      b.colour.at<cv::Vec3f>(r, c) = {median(channel[0]), median(channel[1]), median(channel[2])};
      const cv::Mat t = b.cell_template(r, c, 1.0);
      for (const auto& im : in.images) collect_paint(im(grid.cell(r, c)), t, b.colour.at<cv::Vec3f>(r, c), paint, seen);
    }
  }
  // Paint needs a few hundred pixels' worth of evidence (1 in 500 of those
  // seen); its colour is the far end of those pixels (the rest are edges
  // blurred or worn into the carpet).
  if (paint[0].size() * 500 >= seen) {
    b.paint = {quantile_of(paint[0], 0.9), quantile_of(paint[1], 0.9), quantile_of(paint[2], 0.9)};
  }
}

// Each cell's cut and E (fitted), the spread of D/E and the paint fit's cut.
void capture_expected(const CaptureInput& in, const grid::CellGrid& grid, FloorBank& b) {
  cv::Mat raw = cv::Mat::zeros(grid.rows(), grid.cols(), CV_32F), use = cv::Mat::zeros(grid.rows(), grid.cols(), CV_8U);
  std::vector<std::vector<float>> sads(static_cast<std::size_t>(grid.count()));
  b.cut = cv::Mat::zeros(grid.rows(), grid.cols(), CV_32F);
  for (int r = 0; r < grid.rows(); ++r) {
    if (!b.row_has_floor(r)) continue;
    for (int c = 0; c < grid.cols(); ++c) {
      const cv::Mat t = b.cell_template(r, c, 1.0);
      const auto paint_colour = b.cell_paint(r, c, 1.0);
      std::vector<float> d;
      std::array<std::uint64_t, 256> hist{};
      for (const auto& im : in.images) {
        d.push_back(static_cast<float>(cell_sums(im(grid.cell(r, c)), t, paint_colour, 255, b.row_step).floor_sad));
        box_histogram(im(grid.cell(r, c)), t, paint_colour, hist);
      }
      b.cut.at<float>(r, c) = quantile(hist, 0.999);
      raw.at<float>(r, c) = std::max(1.f, median(d));
      use.at<std::uint8_t>(r, c) = 1;
      sads[static_cast<std::size_t>(r * grid.cols() + c)] = std::move(d);
    }
  }
  if (b.has_paint()) b.paint_cut = paint_cut(in.images, grid, b);
  b.expected_sad = fit_polynomial(raw, use, in.polynomial_degree);
  std::vector<float> n;
  for (int i = 0; i < grid.count(); ++i) {
    const int r = i / grid.cols(), c = i % grid.cols();
    if (!use.at<std::uint8_t>(r, c)) continue;
    float& e = b.expected_sad.at<float>(r, c);
    e = std::max(e, 0.5f * raw.at<float>(r, c));  // a polynomial can dip under zero far from the data
    for (float d : sads[static_cast<std::size_t>(i)]) n.push_back(d / e);
  }
  const float mid = median(n);
  for (float& v : n) v = std::fabs(v - mid);
  b.spread = 1.4826f * median(n);
}

}  // namespace

Result<FloorBank> capture_bank(const CaptureInput& in, const grid::CellGrid& grid) {
  if (auto error = check_input(in, grid)) return *error;
  FloorBank b;
  b.tilt_deg = in.tilt_deg;
  b.row_step = std::clamp(in.row_step, 1, 16);
  capture_appearance(in, grid, b);
  capture_expected(in, grid, b);
  return b;
}

}  // namespace percept::freespace
