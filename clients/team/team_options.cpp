#include "team/team_options.hpp"

#include <iostream>

#include "cat/cat_options.hpp"
#include "cli/standard_options.hpp"
#include "logging/logging.hpp"

namespace percept::team {

namespace po = boost::program_options;

namespace {

constexpr const char* kSummary =
    "Shows one view of a team of robots: subscribes to each perceptd (HOST[:PORT] ...,\n"
    "TCP, default localhost) or receives every robot's frames from a multicast group\n"
    "(--multicast), and every --interval prints each robot's latest objects and their\n"
    "age, which robot sees the ball and how far, and, from the robots whose frames\n"
    "carry a field pose, the ball and the robots merged in field coordinates.";

void register_settings(settings::Registry& r, TeamOptions& o) {
  auto& f = o.view.fuse;
  r.add("team.ball_gate_cm", &f.ball_gate_cm, "two groups of ball observations from different robots merge when their positions are this near, cm");
  r.add("team.robot_gate_cm", &f.robot_gate_cm, "likewise for robots (teammate, opponent, obstacle), cm");
  r.add("team.min_range_cm", &f.min_range_cm,
        "the merge weighs each observation by 1 / range; ranges below this count as this, cm");
  r.add("team.robot_radius_cm", &f.robot_radius_cm,
        "a robot is ranged at its near side: its field point is put this much farther, at its centre, cm");
  r.add("team.max_age_ms", &o.view.max_age_ms,
        "a robot's latest frame older than this (now - t_capture_us) is stale: shown, not merged; 0: never stale");
  cat::register_client_settings(r, o.source.client);
  r.add_choice("log.level", &o.log_level, log_level_names(), "least severe log level shown (stderr)");
}

struct Raw {
  std::vector<std::string> hosts;
  std::string format = "table", wire = "proto", multicast;
};

void add_options(po::options_description& desc, Raw& raw, TeamOptions& o) {
  desc.add_options()
      ("host", po::value(&raw.hosts)->value_name("HOST[:PORT]"), "a robot's perceptd (positional, repeatable)")
      ("format", po::value(&raw.format)->default_value("table"), "output: table (a block a view) or json (a line a view)")
      ("wire", po::value(&raw.wire)->default_value("proto"), "TCP format: proto (port 5510) or text (port 5511)")
      ("interval", po::value(&o.interval_s)->default_value(0.5)->value_name("SECONDS"), "time between views")
      ("count", po::value(&o.count)->default_value(0), "stop after this many views; 0: no limit")
      ("duration", po::value(&o.duration_s)->default_value(0.0)->value_name("SECONDS"), "stop after this long; 0: no limit")
      ("multicast", po::value(&raw.multicast)->value_name("GROUP:PORT"), "receive the multicast group (perceptd's default 239.255.80.67:5513)")
      ("interface", po::value(&o.interface_address)->value_name("ADDR"), "multicast: the interface's address (default: the system's choice)");
}

// Checks and converts what add_options read; an error message or "".
std::string apply(const Raw& raw, TeamOptions& o) {
  const auto format = view_format_from_name(raw.format);
  if (!format) return "--format must be table or json";
  o.format = *format;
  const auto wire = client::wire_from_name(raw.wire);
  if (!wire) return "--wire must be proto or text";
  o.source.client.wire = *wire;
  if (!(o.interval_s > 0)) return "--interval must be over 0";
  if (o.duration_s < 0) return "--duration must not be negative";
  const auto& f = o.view.fuse;
  if (f.ball_gate_cm < 0 || f.robot_gate_cm < 0 || f.robot_radius_cm < 0 || !(f.min_range_cm > 0)) {
    return "team.*_gate_cm and team.robot_radius_cm must not be negative, team.min_range_cm must be over 0";
  }
  return cat::parse_servers(raw.hosts, raw.multicast, client::default_port(*wire), o.hosts, o.multicast);
}

}  // namespace

std::optional<int> parse_team_options(int argc, const char* const* argv, TeamOptions& out) {
  settings::Registry registry;
  register_settings(registry, out);
  po::options_description desc;  // under the standard options' caption
  Raw raw;
  add_options(desc, raw, out);
  return cat::parse_program(argc, argv, "percept-team", kSummary, registry, desc, [&] { return apply(raw, out); });
}

}  // namespace percept::team
