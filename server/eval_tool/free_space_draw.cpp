#include "eval_tool/free_space_draw.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace percept::eval {

cv::Mat draw_free_space(const cv::Mat& image, const grid::CellGrid& grid, const v1::FreeSpaceGrid& g,
                        const freespace::MatchResult& m, const std::string& truth_free) {
  cv::Mat vis = image.clone();
  const std::string& cells = g.cells();
  for (int k = 0; k < grid.count() && k < static_cast<int>(cells.size()); ++k) {
    const auto i = static_cast<std::size_t>(k);
    const cv::Rect rc = grid.cell(k / grid.cols(), k % grid.cols());
    const cv::Scalar col = cells[i] == 1 ? cv::Scalar(0, 220, 0) : cells[i] == 0 ? cv::Scalar(0, 0, 255) : cv::Scalar(160, 160, 160);
    const bool thin = truth_free.empty() || (i < truth_free.size() && truth_free[i] == 1);
    cv::rectangle(vis, rc, col, thin ? 1 : 3);
    if (i < m.normalised.size() && std::isfinite(m.normalised[i])) {
      cv::putText(vis, cv::format("%.2f", m.normalised[i]), rc.tl() + cv::Point(3, 13), cv::FONT_HERSHEY_PLAIN, 0.9, col);
      cv::putText(vis, cv::format("%.1f%%", 100 * m.outliers[i]), rc.tl() + cv::Point(3, 26), cv::FONT_HERSHEY_PLAIN, 0.9, col);
    }
  }
  if (g.has_interest() && static_cast<int>(g.interest().cell()) < grid.count()) {
    const int k = static_cast<int>(g.interest().cell());
    const cv::Rect rc = grid.cell(k / grid.cols(), k % grid.cols());
    cv::circle(vis, (rc.tl() + rc.br()) / 2, rc.height / 2, cv::Scalar(0, 255, 255), 2);
  }
  return vis;
}

}  // namespace percept::eval
