#include "vision/haar/detector.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "vision/haar/compiled_cascade.hpp"

namespace percept::vision {
namespace {

// Scans one band of one pyramid level: `band` is the resized image whose
// pixel (0, 0) is original pixel `origin`; windows with scaled top rows
// [y0, y1]. `compiled` is the cascade compiled for the tables' stride:
// that of the first band, the widest (the scales grow), and it serves every
// later one.
void scan_band(const Cascade& c, std::optional<CompiledCascade>& compiled, const cv::Mat& band, double s, cv::Point origin,
               int y0, int y1, cv::Size original, bool pad_allowed, std::vector<cv::Rect>& hits, ScanStats* stats) {
  // One pair of tables per thread, kept from band to band and frame to
  // frame: allocating them afresh for every band cost a tenth of the scan
  // in page faults.
  thread_local IntegralImage ii;
  const auto t0 = std::chrono::steady_clock::now();
  if (!compiled || compiled->stride() < band.cols + 1) compiled.emplace(c, band.cols + 1);
  ii.assign(band, compiled->stride());
  const auto t1 = std::chrono::steady_clock::now();
  const int step = s > 2.0 ? 1 : 2;
  const cv::Size win(static_cast<int>(std::lround(c.window.width * s)), static_cast<int>(std::lround(c.window.height * s)));
  y0 = std::max(y0, 0);
  y1 = std::min(y1, band.rows - c.window.height);
  // Most windows are flat: a pass along each row of windows finds them
  // first, in single precision and in a loop the compiler vectorises. A
  // window it calls flat (contrast below 98 % of OpenCV's threshold, an
  // error of under 1 % of it) is flat in the exact test too; the others
  // take the exact test (stages_passed_block), so the decisions are
  // OpenCV's.
  const int inner_w = c.window.width - 2, inner_h = c.window.height - 2, columns = band.cols - c.window.width + 1;
  const float area = static_cast<float>(inner_w * inner_h), flat_below = 98.0f * area * area;
  thread_local std::vector<float> contrast;
  if (columns <= 0) return;
  contrast.resize(static_cast<std::size_t>(columns));
  for (int y = y0; y <= y1; y += step) {
    {
      const std::int32_t* st = ii.sum_row(y + 1) + 1;
      const std::int32_t* sb = ii.sum_row(y + 1 + inner_h) + 1;
      const std::uint32_t* qt = ii.squared_sum_row(y + 1) + 1;
      const std::uint32_t* qb = ii.squared_sum_row(y + 1 + inner_h) + 1;
      float* out = contrast.data();
      for (int x = 0; x < columns; ++x) {
        const auto sum = static_cast<float>(sb[x + inner_w] - sb[x] - st[x + inner_w] + st[x]);
        const auto sq = static_cast<float>(static_cast<std::int32_t>(qb[x + inner_w] - qb[x] - qt[x + inner_w] + qt[x]));
        out[x] = area * sq - sum * sum;
      }
    }
    // Windows go to the cascade kBlock at a time (compiled_cascade.hpp);
    // a block that is clearly flat throughout costs its compares. Flat
    // windows are counted here and added once per row.
    const float* flatness = contrast.data();
    constexpr int kBlock = CompiledCascade::kBlock;
    long flat = 0;
    for (int x = 0; x < columns; x += kBlock * step) {
      const int count = std::min(kBlock, (columns - x + step - 1) / step);
      bool all_flat = true;
      for (int j = 0; j < count; ++j) all_flat &= flatness[x + step * j] < flat_below;
      if (all_flat) {
        flat += count;
        continue;
      }
      int passed[kBlock];
      compiled->stages_passed_block(ii, {x, y}, step, count, passed);
      for (int j = 0; j < count; ++j) {
        if (passed[j] < 0) {
          ++flat;
          continue;
        }
        if (passed[j] < static_cast<int>(c.stages.size())) {
          if (stats) ++stats->rejected_at[static_cast<std::size_t>(passed[j])];
          continue;
        }
        const int wx = x + step * j;
        const cv::Rect r(origin.x + static_cast<int>(std::lround(wx * s)), origin.y + static_cast<int>(std::lround(y * s)),
                         win.width, win.height);
        // Inside-only scans clip the rounding overshoot; windows allowed
        // past the edge are returned whole (the caller pads them).
        if (!pad_allowed) {
          const cv::Rect inside = r & cv::Rect({0, 0}, original);
          if (!inside.empty()) hits.push_back(inside);
        } else {
          hits.push_back(r);
        }
      }
    }
    if (stats) {
      stats->windows += (columns + step - 1) / step;
      stats->flat += flat;
    }
  }
  if (stats) {
    stats->band_pixels += static_cast<long>(band.total());
    stats->integral_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
    stats->windows_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
  }
}

}  // namespace

std::vector<cv::Rect> scan(const Cascade& c, const cv::Mat& gray, const ScanOptions& o, ScanStats* stats) {
  std::vector<cv::Rect> hits;
  if (stats) stats->rejected_at.assign(c.stages.size(), 0);
  const cv::Size min = o.min_size.width > 0 ? o.min_size : c.window;
  const cv::Size max = o.max_size.width > 0 ? o.max_size : gray.size();
  // Below the window's own size the image is upsampled (scale < 1).
  const double first = std::min(1.0, std::max(static_cast<double>(min.width) / c.window.width,
                                              static_cast<double>(min.height) / c.window.height));
  thread_local cv::Mat scaled, padded;  // kept like the integral tables: no page faults from band to band
  std::optional<CompiledCascade> compiled;
  for (double s = first;; s *= o.scale_factor) {
    const cv::Size win(static_cast<int>(std::lround(c.window.width * s)), static_cast<int>(std::lround(c.window.height * s)));
    const int px = static_cast<int>(std::lround(o.outside * win.width));
    const int py = static_cast<int>(std::lround(o.outside * win.height));
    if (win.width > max.width || win.height > max.height || win.width > gray.cols + 2 * px ||
        win.height > gray.rows + 2 * py) {
      break;
    }
    if (win.width < min.width || win.height < min.height) continue;
    const cv::Size sz(static_cast<int>(std::lround((gray.cols + 2 * px) / s)),
                      static_cast<int>(std::lround((gray.rows + 2 * py) / s)));
    if (sz.width < c.window.width || sz.height < c.window.height) break;
    std::vector<std::pair<int, int>> bands;
    if (o.rows) {
      bands = o.rows(win.height);
    } else {
      bands = {{-py, gray.rows + py - win.height}};
    }
    for (const auto& [top, last] : bands) {
      const auto resize_start = std::chrono::steady_clock::now();
      // The original rows this band's windows cover (a pixel more each side
      // for the interpolation), padded where they pass the image.
      const int a = std::max(-py, top - 1);
      const int b = std::min(gray.rows + py, last + win.height + 1);
      if (b - a < win.height) continue;
      const int band_rows = static_cast<int>(std::lround((b - a) / s));
      if (band_rows < c.window.height) continue;
      const cv::Range rows(std::max(0, a), std::min(gray.rows, b));
      cv::Point origin(-px, a);
      if (px > 0 || a < 0 || b > gray.rows) {
        // Resized first, then padded at the smaller size (the border
        // repeated): the same pixels, a fraction of the copying.
        const int left = static_cast<int>(std::lround(px / s));
        const int up = static_cast<int>(std::lround((rows.start - a) / s));
        const int inside_rows = std::max(1, static_cast<int>(std::lround(rows.size() / s)));
        cv::resize(gray.rowRange(rows), padded, {std::max(1, sz.width - 2 * left), inside_rows}, 0, 0, cv::INTER_LINEAR);
        cv::copyMakeBorder(padded, scaled, up, std::max(0, band_rows - up - inside_rows), left, left, cv::BORDER_REPLICATE);
        origin = {-static_cast<int>(std::lround(left * s)), a};
      } else {
        cv::resize(gray.rowRange(rows), scaled, {sz.width, band_rows}, 0, 0, cv::INTER_LINEAR);
      }
      if (stats) stats->resize_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - resize_start).count();
      scan_band(c, compiled, scaled, s, origin, static_cast<int>(std::floor((top - a) / s)),
                static_cast<int>(std::ceil((last - a) / s)), gray.size(), o.outside > 0, hits, stats);
    }
  }
  if (o.min_neighbors > 0) cv::groupRectangles(hits, o.min_neighbors, 0.2);
  return hits;
}

std::vector<cv::Rect> group_windows(const std::vector<cv::Rect>& windows, int min_count, std::vector<int>* counts) {
  if (counts) counts->clear();
  if (windows.empty()) return {};  // cv::partition takes &windows[0]
  std::vector<int> labels;
  const int n = cv::partition(windows, labels, [](const cv::Rect& a, const cv::Rect& b) {
    const double d = 0.2 * (std::min(a.width, b.width) + std::min(a.height, b.height)) * 0.5;
    return std::abs(a.x - b.x) <= d && std::abs(a.y - b.y) <= d && std::abs(a.x + a.width - b.x - b.width) <= d &&
           std::abs(a.y + a.height - b.y - b.height) <= d;
  });
  std::vector<cv::Rect2d> sum(static_cast<std::size_t>(n));
  std::vector<int> count(static_cast<std::size_t>(n), 0);
  for (std::size_t i = 0; i < windows.size(); ++i) {
    const auto g = static_cast<std::size_t>(labels[i]);
    sum[g].x += windows[i].x;
    sum[g].y += windows[i].y;
    sum[g].width += windows[i].width;
    sum[g].height += windows[i].height;
    ++count[g];
  }
  std::vector<cv::Rect> out;
  for (std::size_t g = 0; g < sum.size(); ++g) {
    if (count[g] < min_count) continue;
    if (counts) counts->push_back(count[g]);
    const double c = count[g];
    out.emplace_back(static_cast<int>(std::lround(sum[g].x / c)), static_cast<int>(std::lround(sum[g].y / c)),
                     static_cast<int>(std::lround(sum[g].width / c)), static_cast<int>(std::lround(sum[g].height / c)));
  }
  return out;
}

}  // namespace percept::vision
