#pragma once
// UdpFanout: frames as datagrams. Unicast subscriptions (made over TCP or by
// a command datagram to net.udp_port, which is answered to its sender) lapse
// net.udp_lease_s after their last subscribe unless renewed; the multicast
// group, when on, gets every frame as a Protobuf ServerMessage. A frame too
// large for a datagram is trimmed or not sent, and counted (frame_encoding).

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include <utility>  // Boost 1.74 Asio uses std::exchange without including it
#include <boost/asio.hpp>

#include "net/commands.hpp"
#include "net/frame_encoding.hpp"
#include "net/net_config.hpp"
#include "net/rate_gate.hpp"

namespace percept::net {

inline constexpr std::string_view kErrTooManySubscriptions = "too_many_subscriptions";
inline constexpr std::string_view kErrBadAddress = "bad_address";

struct UdpFigures {
  std::uint64_t subscriptions = 0, lapsed = 0, commands = 0, bad_commands = 0;
  std::uint64_t sent = 0, trimmed = 0, too_large = 0, send_errors = 0, multicast_sent = 0;
};

class UdpFanout {
 public:
  // Answers a command that came by datagram (the reply's bytes).
  using CommandHandler =
      std::function<std::string(Wire wire, const Command&, const boost::asio::ip::udp::endpoint& sender)>;

  UdpFanout(boost::asio::io_context& io, const NetConfig& config, CommandHandler handler);
  // Binds the command port (and opens the multicast socket when enabled);
  // throws std::runtime_error naming the address.
  void start(const boost::asio::ip::address& bind);
  void stop();
  std::uint16_t port() const { return port_; }

  // Adds or renews a subscription; empty, or an error code. `sender` stands
  // in for an empty host (a command that came by datagram).
  std::string_view subscribe(const SubscribeCommand& s, const boost::asio::ip::udp::endpoint* sender,
                             std::string& message);
  void unsubscribe(const boost::asio::ip::udp::endpoint& target);
  void send(FrameEncodings& frame);
  // Any thread.
  UdpFigures figures() const;

 private:
  struct Subscription {
    SubscribeCommand command;
    Micros expires_us = 0;
    RateGate rate;
  };
  void receive();
  void send_one(boost::asio::ip::udp::socket& socket, const boost::asio::ip::udp::endpoint& to, FrameEncodings& f,
                const View& view);

  const NetConfig& config_;
  CommandHandler handler_;
  boost::asio::ip::udp::socket socket_;
  std::unique_ptr<boost::asio::ip::udp::socket> multicast_;
  boost::asio::ip::udp::endpoint multicast_group_;
  std::array<char, 65536> buf_{};
  boost::asio::ip::udp::endpoint sender_;
  std::map<boost::asio::ip::udp::endpoint, Subscription> subs_;
  std::uint16_t port_ = 0;
  // Counted on the io thread, read from any.
  struct Counters {
    std::atomic<std::uint64_t> subscriptions{0}, lapsed{0}, commands{0}, bad_commands{0};
    std::atomic<std::uint64_t> sent{0}, trimmed{0}, too_large{0}, send_errors{0}, multicast_sent{0};
  } figures_;
};

}  // namespace percept::net
