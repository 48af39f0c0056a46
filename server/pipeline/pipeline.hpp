#pragma once
// Pipeline: the stages in order, each timed into Frame.timings and into its
// own running figures (frames, mean and worst time since the last read), as
// SSL-Vision's stack of plugins does. A stage that throws is counted, logged
// once per new reason, and the frame goes on to the next stage.

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "pipeline/stage.hpp"

namespace percept::pipeline {

struct StageFigures {
  std::string name;
  bool enabled = true;
  std::uint64_t frames = 0;   // since the start
  std::uint64_t errors = 0;   // exceptions it let through, since the start
  double total_ms = 0;        // since the start
  double mean_ms = 0;         // over the frames since the last figures()
  double max_ms = 0;          // likewise
};

class Pipeline {
 public:
  void add(std::unique_ptr<Stage> stage, bool enabled = true);
  // Runs every enabled stage on `context`, in the order they were added.
  void run(FrameContext& context);
  // Each stage's figures; with `new_window`, the mean and the worst time
  // start again (the status line's per-interval figures).
  std::vector<StageFigures> figures(bool new_window = true);
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::unique_ptr<Stage> stage;
    StageFigures figures;
    std::uint64_t window_frames = 0;
    double window_ms = 0;
    std::string last_error;
  };
  std::vector<Entry> entries_;
  std::mutex mutex_;  // figures are read from the status thread
};

}  // namespace percept::pipeline
