#include "cat/cat_options.hpp"

#include <iostream>

#include "cli/standard_options.hpp"
#include "client/commands.hpp"
#include "logging/logging.hpp"

namespace percept::cat {

namespace po = boost::program_options;

namespace {

constexpr const char* kSummary =
    "Prints the frames of one or more perceptd (HOST[:PORT] ..., default localhost)\n"
    "as the text protocol, JSON lines or a table, over TCP (--wire), UDP (--udp)\n"
    "or multicast (--multicast). On exit (--count, --duration, SIGINT, SIGTERM)\n"
    "prints to stderr the frames received, those missing by frame number per\n"
    "robot, and the latency from t_sent_us and t_capture_us to receipt.";

void register_settings(settings::Registry& r, CatOptions& o) {
  register_client_settings(r, o.source.client);
  r.add_choice("log.level", &o.log_level, log_level_names(), "least severe log level shown (stderr)");
}

struct Raw {
  std::vector<std::string> hosts;
  std::string format = "text", wire = "proto", kinds, multicast;
  double rate_hz = 0;
  int udp_port = -1;
  bool free_space = false, paper = false;
};

void add_options(po::options_description& desc, Raw& raw, CatOptions& o) {
  desc.add_options()
      ("host", po::value(&raw.hosts)->value_name("HOST[:PORT]"), "perceptd to read (positional, repeatable)")
      ("format", po::value(&raw.format)->default_value("text"), "output: text (frame_text), json (a line each), table, grid (the free-space grid drawn)")
      ("wire", po::value(&raw.wire)->default_value("proto"), "TCP format: proto (port 5510) or text (port 5511)")
      ("count", po::value(&o.count)->default_value(0), "stop after this many frames; 0: no limit")
      ("duration", po::value(&o.duration_s)->default_value(0.0)->value_name("SECONDS"), "stop after this long; 0: no limit")
      ("kinds", po::value(&raw.kinds)->value_name("LIST"), "only these kinds, e.g. ball,goal (default: all)")
      ("rate", po::value(&raw.rate_hz)->default_value(0.0)->value_name("HZ"), "at most this many frames a second; 0: every frame")
      ("free-space", po::bool_switch(&raw.free_space), "ask for the free-space grid")
      ("paper", po::bool_switch(&raw.paper), "text wire: only the paper's keys")
      ("udp", po::value(&raw.udp_port)->value_name("PORT"),
       "receive datagrams on PORT (0: any free; PORT+i for the i-th host), subscribing by a datagram to HOST's UDP port (default 5512)")
      ("multicast", po::value(&raw.multicast)->value_name("GROUP:PORT"), "receive the multicast group (perceptd's default 239.255.80.67:5513)")
      ("interface", po::value(&o.interface_address)->value_name("ADDR"), "multicast: the interface's address (default: the system's choice)");
}

// Checks and converts what add_options read; an error message or "".
std::string apply(const Raw& raw, CatOptions& o) {
  const auto format = output_format_from_name(raw.format);
  if (!format) return "--format must be text, json, table or grid";
  o.format = *format;
  const auto wire = client::wire_from_name(raw.wire);
  if (!wire) return "--wire must be proto or text";
  o.source.client.wire = *wire;
  std::string bad;
  const auto kinds = client::parse_kinds(raw.kinds, &bad);
  if (!kinds) return "--kinds: unknown kind '" + bad + "' (ball, teammate, opponent, goal, obstacle)";
  auto& s = o.source.subscription;
  for (auto k : *kinds) s.add_kinds(k);
  s.set_max_rate_hz(static_cast<float>(raw.rate_hz));
  s.set_free_space(raw.free_space || o.format == OutputFormat::kGrid);
  s.set_paper_keys_only(raw.paper);
  if (raw.udp_port < -1 || raw.udp_port > 65535) return "--udp: a port is 0..65535";
  if (raw.udp_port >= 0) o.udp_port = static_cast<std::uint16_t>(raw.udp_port);
  const auto default_port = o.udp_port ? client::kUdpCommandPort : client::default_port(*wire);
  return parse_servers(raw.hosts, raw.multicast, default_port, o.hosts, o.multicast);
}

}  // namespace

std::optional<int> parse_cat_options(int argc, const char* const* argv, CatOptions& out) {
  settings::Registry registry;
  register_settings(registry, out);
  po::options_description desc;  // under the standard options' caption
  Raw raw;
  add_options(desc, raw, out);
  return parse_program(argc, argv, "percept-cat", kSummary, registry, desc, [&] { return apply(raw, out); });
}

std::string parse_servers(const std::vector<std::string>& hosts, const std::string& multicast,
                          std::uint16_t default_port, std::vector<client::Endpoint>& out_hosts,
                          std::optional<client::Endpoint>& out_multicast) {
  if (!multicast.empty()) {
    out_multicast = client::parse_endpoint(multicast, client::kMulticastPort);
    if (!out_multicast) return "--multicast expects GROUP:PORT, e.g. 239.255.80.67:5513";
  }
  for (const auto& h : hosts) {
    auto e = client::parse_endpoint(h, default_port);
    if (!e) return "bad HOST[:PORT] '" + h + "'";
    out_hosts.push_back(*e);
  }
  if (out_hosts.empty() && !out_multicast) out_hosts.push_back({"localhost", default_port});
  return "";
}

std::optional<int> parse_program(int argc, const char* const* argv, const char* program, const char* summary,
                                 settings::Registry& registry, po::options_description& own,
                                 const std::function<std::string()>& apply) {
  cli::StandardOptions standard;
  po::options_description desc("Options");
  cli::add_standard_options(desc, standard);
  desc.add(own);
  po::positional_options_description positional;
  positional.add("host", -1);
  po::variables_map vm;
  if (auto code = cli::parse(argc, argv, program, summary, desc, standard, registry, vm, &positional)) return code;
  if (const auto error = apply(); !error.empty()) {
    std::cerr << program << ": " << error << " (try --help)\n";
    return 2;
  }
  return std::nullopt;
}

}  // namespace percept::cat
