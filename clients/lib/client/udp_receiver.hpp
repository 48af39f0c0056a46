#pragma once
// UdpReceiver: frames from perceptd as datagrams (docs/network.md, "UDP"),
// either unicast to a local port (subscribed by a datagram to perceptd's UDP
// command port, or over a TCP Client with transport UDP) or from a multicast
// group. Each datagram is one ServerMessage or one text line; both come out
// as v1::ServerMessage. A subscription made here is renewed at a third of
// the lease. One thread at a time may use a receiver.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "client/client.hpp"
#include "client/endpoint.hpp"
#include "client/wire.hpp"
#include "error/result.hpp"
#include "percept.pb.h"

namespace percept::client {

struct UdpStats {
  std::uint64_t datagrams = 0;
  std::uint64_t frames = 0;
  std::uint64_t bad_datagrams = 0;  // not a ServerMessage nor a text line we read
  std::uint64_t renewals = 0;       // subscribe datagrams sent after the first
};

class UdpReceiver {
 public:
  // Binds `bind_address`:`port` (port 0: any free one, see local_port()).
  static Result<UdpReceiver> open_unicast(std::uint16_t port, const std::string& bind_address = "0.0.0.0");
  // Joins `group` on the interface with address `interface_address` (empty:
  // the system's choice) and receives on the group's `port`.
  static Result<UdpReceiver> open_multicast(const std::string& group, std::uint16_t port,
                                            const std::string& interface_address = "");

  ~UdpReceiver();
  UdpReceiver(UdpReceiver&&) noexcept;
  UdpReceiver& operator=(UdpReceiver&&) noexcept;

  // Subscribes by a datagram to perceptd's UDP command port `server`, for
  // frames to this receiver's port (the host left empty: perceptd uses the
  // sender's address). `command_wire` is the command's form; frames come in
  // `subscription.format()`. Waits up to `timeout` for the reply, and then
  // renews the subscription every `lease_s` / 3 from next_*().
  Result<v1::Ack> subscribe(const Endpoint& server, v1::Subscribe subscription, Wire command_wire, Duration timeout,
                            double lease_s = 10.0);

  std::optional<v1::Frame> next_frame(Duration timeout);
  // Frames and replies (an ack of a renewal, an error).
  std::optional<v1::ServerMessage> next_message(Duration timeout);

  std::uint16_t local_port() const;
  Micros last_receipt_us() const;
  std::optional<ParseError> last_error() const;
  UdpStats stats() const;

 private:
  struct Impl;
  explicit UdpReceiver(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace percept::client
