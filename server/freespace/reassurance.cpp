#include "freespace/reassurance.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace percept::freespace {
namespace {

constexpr double kSide = 24;  // px: a template is matched no larger than this on its longer side

}  // namespace

void Reassurance::add(std::string label, cv::Mat image) {
  if (image.type() != CV_8UC3 || image.cols < 4 || image.rows < 4) {
    throw std::invalid_argument("reassurance: a template must be a BGR image of at least 4x4 px");
  }
  templates_.emplace_back(std::move(label), std::move(image));
}

std::optional<Recognised> Reassurance::check(const cv::Mat& image, cv::Rect region, double min_score) const {
  region &= cv::Rect(0, 0, image.cols, image.rows);
  if (region.width < 4 || region.height < 4) return std::nullopt;
  // The region at 1, 1/2, 1/4 and 1/8 of its size: each match is made at the
  // level where the template's longer side is at most kSide px, cheaply.
  std::vector<cv::Mat> levels{image(region)};
  while (levels.size() < 4 && levels.back().cols >= 16 && levels.back().rows >= 16) {
    cv::Mat half;
    cv::pyrDown(levels.back(), half);
    levels.push_back(half);
  }
  std::optional<Recognised> best;
  cv::Mat scaled, score;
  for (const auto& [label, t] : templates_) {
    for (double s = 0.5; s <= 2.0 + 1e-9; s *= std::sqrt(2.0)) {
      std::size_t level = 0;
      while (level + 1 < levels.size() && std::max(t.cols, t.rows) * s / static_cast<double>(1 << level) > kSide) ++level;
      const double f = s / static_cast<double>(1 << level);
      const cv::Size size(static_cast<int>(std::lround(t.cols * f)), static_cast<int>(std::lround(t.rows * f)));
      const cv::Mat& area = levels[level];
      if (size.width < 4 || size.height < 4 || size.width > area.cols || size.height > area.rows) continue;
      cv::resize(t, scaled, size, 0, 0, cv::INTER_AREA);
      cv::matchTemplate(area, scaled, score, cv::TM_CCOEFF_NORMED);
      double top = 0;
      cv::minMaxLoc(score, nullptr, &top);
      if (std::isfinite(top) && top >= min_score && (!best || top > best->score)) best = Recognised{label, top};
    }
  }
  return best;
}

Result<Reassurance> Reassurance::load(const std::string& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) return ParseError{"missing", "reassurance: no folder '" + dir + "'", 0};
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".png") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  Reassurance r;
  for (const auto& f : files) {
    const std::string stem = f.stem().string();
    const std::size_t cut = stem.rfind('_');
    const cv::Mat image = cv::imread(f.string(), cv::IMREAD_COLOR);
    if (image.empty() || image.cols < 4 || image.rows < 4) {
      return ParseError{"bad_image", "reassurance: cannot read '" + f.string() + "' as an image of 4x4 px or more", 0};
    }
    r.add(cut == std::string::npos ? stem : stem.substr(0, cut), image);
  }
  if (r.size() == 0) return ParseError{"empty", "reassurance: no LABEL_N.png template in '" + dir + "'", 0};
  return r;
}

}  // namespace percept::freespace
