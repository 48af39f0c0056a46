#include "fusion/fusion_stage.hpp"

namespace percept::fusion {

void FusionStage::process(pipeline::FrameContext& context) {
  FusionCounts c;
  fusion_.fuse(context.out, context.ir, c);
  objects_ += c.objects;
  with_ir_ += c.with_ir;
  ir_obstacles_ += c.ir_obstacles;
  bad_inputs_ += c.bad_inputs;
}

FusionCounts FusionStage::counts() const {
  return {objects_.load(), with_ir_.load(), ir_obstacles_.load(), bad_inputs_.load()};
}

}  // namespace percept::fusion
