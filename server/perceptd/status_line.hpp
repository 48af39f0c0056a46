#pragma once
// The status line perceptd logs each log.status_interval_s: each part's own
// figures (camera, pipeline stages, link, network), nothing made up.

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "link/link.hpp"
#include "net/server.hpp"
#include "percept.pb.h"
#include "pipeline/pipeline.hpp"

namespace percept::perceptd {

// What the pipeline thread saw since the last line: frames with each kind,
// and the latest frame's objects.
class SeenObjects {
 public:
  void add(const v1::Frame& frame);
  // "ball:30,teammate:12" and the latest objects; resets the counts.
  std::pair<std::string, std::string> take();

 private:
  std::mutex mutex_;
  std::map<std::string, int> seen_;
  v1::Frame latest_;
};

std::string stage_figures(const std::vector<pipeline::StageFigures>& stages);
std::string link_figures(const link::Link* link);
std::string net_figures(const net::ServerFigures& net);

}  // namespace percept::perceptd
