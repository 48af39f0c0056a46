#pragma once
// Stage: one step of perceptd's pipeline (detect, calibrate, fuse, track,
// ...). The pipeline calls process() for every camera image, times it into
// Frame.timings under name(), and skips a stage that is switched off.

#include <string>

#include "pipeline/frame_context.hpp"

namespace percept::pipeline {

class Stage {
 public:
  virtual ~Stage() = default;
  virtual std::string name() const = 0;
  // Must not throw for bad input (an image, a pose): a stage turns a failure
  // into a counted, logged value and leaves the frame usable.
  virtual void process(FrameContext& context) = 0;
};

}  // namespace percept::pipeline
