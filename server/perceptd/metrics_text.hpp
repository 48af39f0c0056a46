#pragma once
// perceptd's Prometheus metrics (text exposition format 0.0.4), from each
// part's own counters: camera, pipeline stages, network, each client, link.

#include <cstdint>
#include <string>
#include <vector>

#include "link/link.hpp"
#include "net/server.hpp"
#include "pipeline/pipeline.hpp"

namespace percept::perceptd {

struct CameraCounters {
  std::uint64_t frames = 0, refused = 0, dropped = 0;
};

std::string metrics_text(std::uint32_t robot_id, const CameraCounters& camera,
                         const std::vector<pipeline::StageFigures>& stages, const net::ServerFigures& net,
                         const std::vector<net::SessionFigures>& sessions, const link::Link* firmware);

}  // namespace percept::perceptd
