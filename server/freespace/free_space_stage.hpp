#pragma once
// FreeSpaceStage: the pipeline's "free_space" stage (docs/free-space.md).
// Each image's grid cells are matched against the floor model's bank for the
// head's tilt, normalised, lit and thresholded into Frame.free_space with
// the interest operator's peak (eq. 6), and the voted motion of eq. 4-5 goes
// into Frame.suggested_motion. On request it
// captures a bank from the next images instead (the floor must be clear),
// adds it to the model and saves the model file.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "camera/camera_model.hpp"
#include "camera/head_geometry.hpp"
#include "cell_grid/cell_grid.hpp"
#include "freespace/floor_matcher.hpp"
#include "freespace/floor_model.hpp"
#include "freespace/interest.hpp"
#include "freespace/reassurance.hpp"
#include "freespace/free_space_config.hpp"
#include "pipeline/stage.hpp"

namespace percept::freespace {

struct FreeSpaceFigures {
  std::uint64_t frames = 0, evaluated = 0;
  std::uint64_t no_bank = 0;        // no bank within the tilt tolerance: every cell unknown
  std::uint64_t bad_image = 0;      // not BGR of the model's size
  std::uint64_t lighting_held = 0;  // a change of light too sudden to follow
  std::uint64_t captures = 0, capture_errors = 0;
  std::uint64_t free_cells = 0, occupied_cells = 0;  // of the last frame
  std::uint64_t paint_checks = 0;   // cells checked for lines (paint_check.hpp)
  std::uint64_t relocks = 0;        // the light taken afresh after lighting.relock_frames
};

class FreeSpaceStage final : public pipeline::Stage {
 public:
  // `model` may have no bank yet (a capture will add one); its grid must be
  // the config's. `save_to`: where a capture writes the model ("" : nowhere).
  // Throws std::invalid_argument for a grid that does not fit the image.
  FreeSpaceStage(const FreeSpaceConfig& config, FloorModel model, const camera::Intrinsics& intrinsics,
                 const camera::HeadGeometry& head, std::string save_to);

  std::string name() const override { return "free_space"; }
  void process(pipeline::FrameContext& context) override;

  // Templates matched at the interest peak (3.8); before the first frame.
  void set_reassurance(Reassurance r) { reassurance_ = std::move(r); }
  // Thread-safe: the next capture_frames images become a bank.
  void request_capture() { capture_requested_ = true; }
  FreeSpaceFigures figures() const;
  // The next frame starts afresh: lighting, voting and the last cells.
  void reset();
  const FloorModel& model() const { return model_; }
  const MatchResult& last_match() const { return last_match_; }

 private:
  void capture(const pipeline::FrameContext& context);
  void evaluate(pipeline::FrameContext& context, const FloorBank& bank, const std::vector<Cell>& last);
  double column_heading(int column, const pipeline::FrameContext& context) const;
  void write_grid(v1::Frame& out) const;
  void recognise(const cv::Mat& image);

  FreeSpaceConfig config_;
  FloorModel model_;
  grid::CellGrid grid_;
  camera::CameraModel camera_;
  camera::HeadGeometry head_;
  std::string save_to_;
  FloorMatcher matcher_;
  VotingFilter voting_;
  std::vector<Cell> cells_;
  MatchResult last_match_;
  std::optional<InterestPeak> interest_;
  Reassurance reassurance_;
  std::optional<Recognised> recognised_;
  std::atomic<bool> capture_requested_{false};
  std::vector<cv::Mat> capture_images_;
  double capture_tilt_ = 0;
  std::atomic<std::uint64_t> frames_{0}, evaluated_{0}, no_bank_{0}, bad_image_{0}, held_{0}, captures_{0},
      capture_errors_{0}, free_{0}, occupied_{0}, paint_checks_{0}, relocks_{0};
};

// The stage's figures for the status line: " free=30/56 fs_no_bank=0 ...".
std::string status_figures(const FreeSpaceFigures& f);

}  // namespace percept::freespace
