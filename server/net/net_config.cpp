#include "net/net_config.hpp"

#include <stdexcept>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <fmt/format.h>

namespace percept::net {

void NetConfig::register_all(settings::Registry& r) {
  r.add("net.enabled", &enabled, "serve frames to clients (TCP, UDP, multicast, metrics)");
  r.add("net.bind_address", &bind_address,
        "address every listener binds; :: takes IPv4 and IPv6 (0.0.0.0 where the host has no IPv6)");
  r.add("net.proto_port", &proto_port, "TCP port of the Protobuf stream; 0: a free port (logged)");
  r.add("net.text_port", &text_port, "TCP port of the s-expression stream; 0: a free port (logged)");
  r.add("net.udp_port", &udp_port, "UDP port for commands by datagram (unicast subscriptions); 0: a free port");
  r.add("net.metrics_enabled", &metrics_enabled, "serve Prometheus metrics over HTTP at /metrics");
  r.add("net.metrics_port", &metrics_port, "TCP port of /metrics (when net.metrics_enabled); 0: a free port (logged)");
  r.add("net.multicast.enabled", &multicast.enabled, "send every frame to the multicast group (Protobuf)");
  r.add("net.multicast.group", &multicast.group, "multicast group address");
  r.add("net.multicast.port", &multicast.port, "multicast UDP port");
  r.add("net.multicast.ttl", &multicast.ttl, "multicast time to live (hops); 1 stays on the local network");
  r.add("net.multicast.interface", &multicast.interface_address,
        "IPv4 address of the interface to send from; empty: the system's choice");
  r.add("net.max_clients", &max_clients, "most TCP connections served at once; one more is refused");
  r.add("net.queue_frames", &queue_frames, "frames queued per client; when full the oldest is dropped and counted");
  r.add("net.send_buffer_bytes", &send_buffer_bytes,
        "kernel send buffer per TCP client (SO_SNDBUF); small keeps frames in our counted queue, not the kernel's; "
        "0: the system's");
  r.add("net.fanout_threads", &fanout_threads,
        "threads that send each frame to the TCP clients (the caller and helpers); 1: all on the network thread");
  r.add("net.stall_timeout_s", &stall_timeout_s, "a client whose writes make no progress this long is disconnected");
  r.add("net.max_command_bytes", &max_command_bytes, "largest Protobuf command accepted");
  r.add("net.max_datagram_bytes", &max_datagram_bytes,
        "largest datagram sent; a bigger frame loses its free space, then its detail, then is not sent (counted)");
  r.add("net.udp_lease_s", &udp_lease_s, "a UDP subscription lapses this long after its last subscribe");
  r.add("net.max_udp_subscriptions", &max_udp_subscriptions, "most UDP unicast subscriptions at once");
  r.add("net.head_lease_s", &head_lease_s, "a head controller's lease lapses this long after its last head command");
  r.add("net.head_token", &head_token, "when set, a head command must carry this token");
  r.add("net.naive_fanout", &naive_fanout,
        "benchmark baseline only: a copy of each frame per client and unbounded queues");
  r.add("commands.max_line_bytes", &command_line_bytes, "longest text command line");
  r.add("commands.max_depth", &command_depth, "deepest list nesting in a text command");
  r.add("commands.max_token_bytes", &command_token_bytes, "longest symbol, number or string in a text command");
  r.add("commands.max_nodes", &command_nodes, "most atoms and lists in a text command");
}

sexp::Limits NetConfig::command_limits() const {
  return {command_line_bytes, command_depth, command_token_bytes, command_nodes};
}

}  // namespace percept::net

namespace percept::net {

boost::asio::ip::address resolve_bind_address(const std::string& configured) {
  boost::system::error_code ec;
  const auto a = boost::asio::ip::make_address(configured, ec);
  if (ec) throw std::runtime_error(fmt::format("net.bind_address '{}' is not an IP address", configured));
  if (a.is_v6() && a.to_v6().is_unspecified()) {
    boost::asio::io_context io;
    boost::asio::ip::tcp::socket probe(io);
    probe.open(boost::asio::ip::tcp::v6(), ec);
    if (ec) return boost::asio::ip::address_v4::any();
  }
  return a;
}

}  // namespace percept::net
