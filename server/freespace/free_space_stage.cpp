#include "freespace/free_space_stage.hpp"

#include <cmath>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "freespace/floor_capture.hpp"
#include "freespace/interest.hpp"

namespace percept::freespace {

FreeSpaceStage::FreeSpaceStage(const FreeSpaceConfig& config, FloorModel model, const camera::Intrinsics& intrinsics,
                               const camera::HeadGeometry& head, std::string save_to)
    : config_(config),
      model_(std::move(model)),
      grid_(static_cast<int>(config.rows), static_cast<int>(config.cols), {intrinsics.width_px, intrinsics.height_px}),
      camera_(intrinsics),
      head_(head),
      save_to_(std::move(save_to)),
      matcher_(config.lighting),
      voting_(config.voting) {
  if (model_.rows == 0) {  // an empty model: the first capture sets its grid
    model_.rows = grid_.rows();
    model_.cols = grid_.cols();
    model_.image = grid_.image();
  }
  if (model_.rows != grid_.rows() || model_.cols != grid_.cols() || model_.image != grid_.image()) {
    throw std::invalid_argument(fmt::format(
        "free space: the floor model holds a {}x{} grid on {}x{} images, but the settings ask for {}x{} on {}x{} "
        "(capture the floor again, or set free_space.rows/cols)", model_.rows, model_.cols, model_.image.width,
        model_.image.height, grid_.rows(), grid_.cols(), grid_.image().width, grid_.image().height));
  }
}

double FreeSpaceStage::column_heading(int column, const pipeline::FrameContext& ctx) const {
  const cv::Rect c = grid_.cell(grid_.rows() - 1, column);
  const Eigen::Vector2d px(c.x + c.width / 2.0, c.y + c.height / 2.0);
  const double pan = ctx.head ? ctx.head->pan_deg : 0, tilt = ctx.head ? ctx.head->tilt_deg : 0;
  const Eigen::Vector3d d = head_.camera_in_robot(pan, tilt).linear() * camera_.ray(px);
  return std::atan2(d.y(), d.x()) * 180 / M_PI;
}

void FreeSpaceStage::capture(const pipeline::FrameContext& ctx) {
  const double tilt = ctx.head ? ctx.head->tilt_deg : 0;
  if (!capture_images_.empty() && std::fabs(tilt - capture_tilt_) > 0.5) {
    spdlog::warn("free_space capture restarted: the head tilted from {:.1f} to {:.1f} deg", capture_tilt_, tilt);
    capture_images_.clear();
  }
  capture_tilt_ = tilt;
  capture_images_.push_back(ctx.camera.image.clone());
  if (capture_images_.size() < std::max<std::uint32_t>(1, config_.capture_frames)) return;
  CaptureInput in;
  in.images = std::move(capture_images_);
  capture_images_.clear();
  in.tilt_deg = tilt;
  in.row_has_floor = rows_with_floor(camera_, head_, grid_, ctx.head ? ctx.head->pan_deg : 0, tilt, config_.max_range_cm);
  in.polynomial_degree = static_cast<int>(config_.polynomial_degree);
  in.row_step = static_cast<int>(config_.row_step);
  capture_requested_ = false;
  auto bank = capture_bank(in, grid_);
  if (!bank) {
    ++capture_errors_;
    spdlog::error("free_space capture failed: {}", bank.error().message);
    return;
  }
  model_.put(std::move(bank).value());
  matcher_.reset();
  ++captures_;
  spdlog::info("free_space captured tilt_deg={:.1f} frames={} banks={}", tilt, in.images.size(), model_.banks.size());
  if (save_to_.empty()) return;
  try {
    save_floor_model(model_, save_to_);
    spdlog::info("free_space saved {}", save_to_);
  } catch (const std::exception& e) {
    ++capture_errors_;
    spdlog::error("free_space {}", e.what());
  }
}

void FreeSpaceStage::recognise(const cv::Mat& image) {
  recognised_.reset();
  if (!interest_ || reassurance_.size() == 0) return;
  const cv::Rect cell = grid_.cell(interest_->cell / grid_.cols(), interest_->cell % grid_.cols());
  const cv::Rect around(cell.x - cell.width / 2, cell.y - cell.height / 2, 2 * cell.width, 2 * cell.height);  // half a cell round it
  recognised_ = reassurance_.check(image, around, config_.reassurance_min_score);
}

void FreeSpaceStage::evaluate(pipeline::FrameContext& ctx, const FloorBank& bank, const std::vector<Cell>& last) {
  last_match_ = matcher_.match(ctx.camera.image, bank, grid_, last, config_.threshold.cut_margin);
  if (last_match_.held) ++held_;
  if (last_match_.relocked) ++relocks_;
  const Classified c = classify(last_match_.normalised, last_match_.outliers, bank.spread, config_.threshold);
  cells_ = c.cells;
  // A free cell with pixels that are not carpet: a line, or something of a colour between carpet and paint.
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    if (cells_[i] != Cell::kFree || !(last_match_.carpet_outliers[i] > config_.threshold.max_outlier_share)) continue;
    ++paint_checks_;
    if (matcher_.paint_outliers(ctx.camera.image, bank, grid_, static_cast<int>(i)) > config_.threshold.max_outlier_share) {
      cells_[i] = Cell::kOccupied;
    }
  }
  ++evaluated_;
  interest_ = interest_peak(last_match_.normalised, grid_.rows(), grid_.cols(), config_.interest_min);
  recognise(ctx.camera.image);
  const Motion m = voting_.push(motion_from_cells(cells_, grid_.rows(), grid_.cols(), config_.max_speed_cm_s,
                                                  [&](int col) { return column_heading(col, ctx); }));
  auto* sm = ctx.out.mutable_suggested_motion();
  sm->set_speed_cm_s(static_cast<float>(m.speed_cm_s));
  sm->set_heading_deg(static_cast<float>(m.heading_deg));
}

void FreeSpaceStage::write_grid(v1::Frame& out) const {
  auto* g = out.mutable_free_space();
  g->set_rows(static_cast<std::uint32_t>(grid_.rows()));
  g->set_cols(static_cast<std::uint32_t>(grid_.cols()));
  g->set_cell_width_px(static_cast<std::uint32_t>(grid_.cell_size().width));
  g->set_cell_height_px(static_cast<std::uint32_t>(grid_.cell_size().height));
  std::string bytes(cells_.size(), '\0');
  for (std::size_t i = 0; i < cells_.size(); ++i) bytes[i] = static_cast<char>(cells_[i]);
  g->set_cells(bytes);
  if (interest_) {
    g->mutable_interest()->set_cell(static_cast<std::uint32_t>(interest_->cell));
    g->mutable_interest()->set_response(static_cast<float>(interest_->response));
    if (recognised_) {
      g->mutable_interest()->set_label(recognised_->label);
      g->mutable_interest()->set_label_score(static_cast<float>(recognised_->score));
    }
  }
}

void FreeSpaceStage::process(pipeline::FrameContext& ctx) {
  ++frames_;
  const std::vector<Cell> last = std::move(cells_);
  interest_.reset();
  recognised_.reset();
  cells_.assign(static_cast<std::size_t>(grid_.count()), Cell::kUnknown);
  const cv::Mat& image = ctx.camera.image;
  if (image.type() != CV_8UC3 || image.size() != grid_.image()) {
    ++bad_image_;
  } else if (capture_requested_) {
    capture(ctx);
  } else if (const FloorBank* bank = model_.bank_for(ctx.head ? ctx.head->tilt_deg : 0, config_.tilt_tolerance_deg)) {
    evaluate(ctx, *bank, last);
  } else {
    ++no_bank_;
  }
  std::uint64_t f = 0, o = 0;
  for (Cell c : cells_) {
    f += c == Cell::kFree;
    o += c == Cell::kOccupied;
  }
  free_ = f;
  occupied_ = o;
  write_grid(ctx.out);
}

void FreeSpaceStage::reset() {
  matcher_.reset();
  voting_.reset();
  cells_.clear();
}

FreeSpaceFigures FreeSpaceStage::figures() const {
  return {frames_, evaluated_, no_bank_, bad_image_, held_, captures_, capture_errors_, free_, occupied_, paint_checks_, relocks_};
}

std::string status_figures(const FreeSpaceFigures& f) {
  return fmt::format(" free={}/{} fs_no_bank={} fs_held={} fs_relocks={} fs_captures={}", f.free_cells,
                     f.free_cells + f.occupied_cells, f.no_bank, f.lighting_held, f.relocks, f.captures);
}

}  // namespace percept::freespace
