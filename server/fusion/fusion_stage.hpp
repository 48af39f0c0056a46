#pragma once
// FusionStage: the pipeline's "fuse" stage, seed 000's Takagi-Sugeno
// camera/IR fusion (frame_fusion.hpp) on each frame's objects, with the IR
// ranges at the image's capture time. It reads only each object's bearing
// and range (and their sources), so a calibration stage may run before it.

#include <atomic>
#include <cstdint>
#include <string>

#include "fusion/frame_fusion.hpp"
#include "pipeline/stage.hpp"

namespace percept::fusion {

class FusionStage final : public pipeline::Stage {
 public:
  // Throws std::invalid_argument for bad settings.
  FusionStage(const FusionConfig& config, const robot::IrGeometry& geometry) : fusion_(config, geometry) {}

  std::string name() const override { return "fuse"; }
  void process(pipeline::FrameContext& context) override;

  // Totals so far (read from any thread; written by the pipeline's).
  FusionCounts counts() const;

 private:
  FrameFusion fusion_;
  std::atomic<std::uint64_t> objects_{0}, with_ir_{0}, ir_obstacles_{0}, bad_inputs_{0};
};

}  // namespace percept::fusion
