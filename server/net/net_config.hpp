#pragma once
// Settings of perceptd's network side (net.*, commands.*): docs/network.md.

#include <cstdint>
#include <string>

#include <utility>  // Boost 1.74 Asio uses std::exchange without including it
#include <boost/asio/ip/address.hpp>

#include "settings/registry.hpp"
#include "sexp/limits.hpp"

namespace percept::net {

struct MulticastConfig {
  bool enabled = false;
  std::string group = "239.255.80.67";
  std::uint32_t port = 5513;
  std::uint32_t ttl = 1;
  std::string interface_address;  // "" lets the system choose
};

struct NetConfig {
  bool enabled = true;
  std::string bind_address = "::";
  std::uint32_t proto_port = 5510, text_port = 5511, udp_port = 5512;
  std::uint32_t metrics_port = 5514;
  bool metrics_enabled = false;
  MulticastConfig multicast;
  std::uint32_t max_clients = 2048;
  std::uint32_t queue_frames = 16;
  std::uint32_t fanout_threads = 2;  // threads sending each frame (FanoutPool)
  std::uint32_t send_buffer_bytes = 65536;  // SO_SNDBUF; 0: the system's
  double stall_timeout_s = 5.0;
  std::uint32_t max_command_bytes = 4096;
  std::uint32_t max_datagram_bytes = 65000;
  double udp_lease_s = 10.0;
  std::uint32_t max_udp_subscriptions = 256;
  double head_lease_s = 2.0;
  std::string head_token;
  // The naive fan-out, for the benchmark's baseline only: every session
  // encodes its own copy of each frame and its queue has no bound.
  bool naive_fanout = false;
  // Bounds on a text command (sexp::Limits' defaults).
  std::uint32_t command_line_bytes = 4096, command_depth = 16, command_token_bytes = 256, command_nodes = 1024;

  sexp::Limits command_limits() const;
  void register_all(settings::Registry& registry);
};

// net.bind_address as an address: "::" becomes "0.0.0.0" where the host has
// no IPv6. Throws std::runtime_error for a value that is not an address.
boost::asio::ip::address resolve_bind_address(const std::string& configured);

}  // namespace percept::net
