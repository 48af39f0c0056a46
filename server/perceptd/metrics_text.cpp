#include "perceptd/metrics_text.hpp"

#include <fmt/format.h>

namespace percept::perceptd {

namespace {

class Exposition {
 public:
  explicit Exposition(std::uint32_t robot) : robot_(fmt::format("robot=\"{}\"", robot)) {}
  void family(std::string_view name, std::string_view type, std::string_view help) {
    out_ += fmt::format("# HELP percept_{} {}\n# TYPE percept_{} {}\n", name, help, name, type);
  }
  void sample(std::string_view name, double value, const std::string& labels = {}) {
    out_ += fmt::format("percept_{}{{{}{}{}}} {}\n", name, robot_, labels.empty() ? "" : ",", labels, value);
  }
  void one(std::string_view name, std::string_view type, std::string_view help, double value) {
    family(name, type, help);
    sample(name, value);
  }
  std::string take() { return std::move(out_); }

 private:
  std::string robot_;
  std::string out_;
};

void stage_metrics(Exposition& e, const std::vector<pipeline::StageFigures>& stages) {
  e.family("stage_frames_total", "counter", "Frames each pipeline stage processed.");
  for (const auto& s : stages) e.sample("stage_frames_total", static_cast<double>(s.frames), "stage=\"" + s.name + "\"");
  e.family("stage_seconds_total", "counter", "Time each pipeline stage spent, seconds.");
  for (const auto& s : stages) e.sample("stage_seconds_total", s.total_ms / 1e3, "stage=\"" + s.name + "\"");
  e.family("stage_errors_total", "counter", "Exceptions each pipeline stage let through.");
  for (const auto& s : stages) e.sample("stage_errors_total", static_cast<double>(s.errors), "stage=\"" + s.name + "\"");
}

void net_metrics(Exposition& e, const net::ServerFigures& n, const std::vector<net::SessionFigures>& sessions) {
  e.one("net_clients", "gauge", "TCP clients connected.", static_cast<double>(n.clients));
  e.one("net_connections_total", "counter", "TCP connections accepted.", static_cast<double>(n.connections));
  e.one("net_refused_total", "counter", "Connections refused at net.max_clients.", static_cast<double>(n.refused));
  e.one("net_stalled_total", "counter", "Clients cut off after net.stall_timeout_s.", static_cast<double>(n.stalled));
  e.one("net_frames_total", "counter", "Frames fanned out.", static_cast<double>(n.frames));
  e.one("net_encodings_total", "counter", "Frame encodings made (one per view and wire).", static_cast<double>(n.encodings));
  e.one("net_drops_total", "counter", "Frames dropped from full client queues.", static_cast<double>(n.drops));
  e.one("net_bad_commands_total", "counter", "Commands refused with an error.",
        static_cast<double>(n.bad_commands + n.udp.bad_commands));
  e.one("udp_subscriptions", "gauge", "UDP unicast subscriptions.", static_cast<double>(n.udp.subscriptions));
  e.one("udp_datagrams_total", "counter", "Unicast frame datagrams sent.", static_cast<double>(n.udp.sent));
  e.one("udp_multicast_total", "counter", "Multicast frame datagrams sent.", static_cast<double>(n.udp.multicast_sent));
  e.one("udp_trimmed_total", "counter", "Datagrams sent without free space or detail.", static_cast<double>(n.udp.trimmed));
  e.one("udp_too_large_total", "counter", "Frames too large for a datagram, not sent.", static_cast<double>(n.udp.too_large));
  e.one("udp_lapsed_total", "counter", "UDP subscriptions that lapsed.", static_cast<double>(n.udp.lapsed));
  e.family("client_frames_total", "counter", "Frames written to each client.");
  for (const auto& s : sessions) {
    e.sample("client_frames_total", static_cast<double>(s.frames_sent), fmt::format("client=\"{}\",peer=\"{}\"", s.id, s.peer));
  }
  e.family("client_drops_total", "counter", "Frames dropped for each client.");
  for (const auto& s : sessions) {
    e.sample("client_drops_total", static_cast<double>(s.frames_dropped), fmt::format("client=\"{}\",peer=\"{}\"", s.id, s.peer));
  }
}

void link_metrics(Exposition& e, const link::Link* firmware) {
  if (!firmware) return;
  const auto s = firmware->stats();
  e.one("link_up", "gauge", "1 while the firmware link is connected.", s.connected ? 1 : 0);
  e.one("link_reports_total", "counter", "SENSORS reports received.", static_cast<double>(s.sensors));
  e.one("link_rejected_total", "counter", "Serial frames rejected (CRC, length, type, overflow, COBS).",
        static_cast<double>(s.bad_crc + s.bad_length + s.unknown_type + s.overflow + s.bad_cobs));
  e.one("link_seq_gaps_total", "counter", "Serial frames missing by sequence number.", static_cast<double>(s.seq_gaps));
  e.one("link_disconnects_total", "counter", "Times the port was lost.", static_cast<double>(s.disconnects));
  e.one("link_restarts_total", "counter", "Firmware restarts seen.", static_cast<double>(s.restarts));
}

}  // namespace

std::string metrics_text(std::uint32_t robot_id, const CameraCounters& camera,
                         const std::vector<pipeline::StageFigures>& stages, const net::ServerFigures& net,
                         const std::vector<net::SessionFigures>& sessions, const link::Link* firmware) {
  Exposition e(robot_id);
  e.one("camera_frames_total", "counter", "Camera frames taken.", static_cast<double>(camera.frames));
  e.one("camera_refused_total", "counter", "Camera frames refused (shape or depth).", static_cast<double>(camera.refused));
  e.one("camera_dropped_total", "counter", "Camera frames dropped while the pipeline was busy.",
        static_cast<double>(camera.dropped));
  stage_metrics(e, stages);
  net_metrics(e, net, sessions);
  link_metrics(e, firmware);
  return e.take();
}

}  // namespace percept::perceptd
