#include "perceptd/status_line.hpp"

#include <set>

#include <fmt/format.h>

#include "frame_text/names.hpp"
#include "vision/stage/vision_stage.hpp"

namespace percept::perceptd {

void SeenObjects::add(const v1::Frame& frame) {
  std::set<std::string> kinds;
  for (const auto& o : frame.objects()) kinds.emplace(frame_text::kind_name(o.kind()));
  const std::lock_guard lock(mutex_);
  for (const auto& k : kinds) ++seen_[k];
  latest_ = frame;
}

std::pair<std::string, std::string> SeenObjects::take() {
  const std::lock_guard lock(mutex_);
  std::string counts;
  for (const auto& [k, n] : seen_) counts += fmt::format("{}{}:{}", counts.empty() ? "" : ",", k, n);
  seen_.clear();
  return {counts.empty() ? "none" : counts, vision::describe_objects(latest_)};
}

std::string stage_figures(const std::vector<pipeline::StageFigures>& stages) {
  std::string out;
  for (const auto& s : stages) {
    if (!s.enabled) continue;
    out += fmt::format(" {}_ms={:.1f} {}_max_ms={:.1f}", s.name, s.mean_ms, s.name, s.max_ms);
    if (s.errors) out += fmt::format(" {}_errors={}", s.name, s.errors);
  }
  return out;
}

std::string link_figures(const link::Link* firmware) {
  if (!firmware) return "link=none";
  const auto s = firmware->stats();
  std::string out = fmt::format("link={} reports={} rejected={}", s.connected ? "up" : "down", s.sensors,
                                s.bad_crc + s.bad_length + s.unknown_type + s.overflow + s.bad_cobs);
  if (const auto ir = firmware->latest()) {
    out += " ir_cm=";
    for (std::size_t i = 0; i < ir->ir.size(); ++i) {
      out += (i ? "," : "") + (ir->ir[i].valid ? fmt::format("{:.1f}", ir->ir[i].range_cm) : std::string("-"));
    }
    out += fmt::format(" head_us={},{}{}", ir->pan_pulse_us, ir->tilt_pulse_us, ir->failsafe ? " failsafe" : "");
  }
  return out;
}

std::string net_figures(const net::ServerFigures& n) {
  return fmt::format("clients={} udp_subscriptions={} sent={} net_drops={} stalled={} bad_commands={}", n.clients,
                     n.udp.subscriptions, n.frames, n.drops, n.stalled, n.bad_commands + n.udp.bad_commands);
}

}  // namespace percept::perceptd
