#pragma once
// Raw loopback clients for the network tests and benchmarks: a TCP
// connection that reads text lines or length-prefixed ServerMessages with a
// deadline, and a UDP socket. Deliberately not the client library, so the
// tests check the wire itself.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "delimited/delimited.hpp"
#include "percept.pb.h"

namespace percept::testing {

class TcpProbe {
 public:
  // Throws std::runtime_error when it cannot connect. `receive_buffer_bytes`
  // (SO_RCVBUF, set before connecting): a small one makes a stall quick.
  TcpProbe(const std::string& host, std::uint16_t port, int receive_buffer_bytes = 0);
  ~TcpProbe();
  TcpProbe(const TcpProbe&) = delete;
  TcpProbe& operator=(const TcpProbe&) = delete;

  // Sends everything (false when the peer has closed).
  bool send(std::string_view bytes);
  // The next line without its newline; nullopt at the deadline or on close.
  std::optional<std::string> line(std::chrono::milliseconds timeout);
  // The next ServerMessage; nullopt at the deadline, on close or bad data.
  std::optional<v1::ServerMessage> message(std::chrono::milliseconds timeout);
  bool closed() const { return closed_; }
  // True when the server closes the connection within `timeout`.
  bool wait_closed(std::chrono::milliseconds timeout);
  int fd() const { return fd_; }
  std::uint16_t local_port() const;

 private:
  bool fill(std::chrono::steady_clock::time_point deadline);
  int fd_ = -1;
  std::string buf_;
  delimited::Decoder decoder_{1u << 24};
  bool closed_ = false;
};

class UdpProbe {
 public:
  explicit UdpProbe(const std::string& bind_host = "127.0.0.1", std::uint16_t port = 0);
  ~UdpProbe();
  std::uint16_t port() const { return port_; }
  void send_to(const std::string& host, std::uint16_t port, std::string_view bytes);
  std::optional<std::string> receive(std::chrono::milliseconds timeout);
  // Joins an IPv4 multicast group on the loopback interface.
  void join(const std::string& group);

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

std::string delimited_command(const v1::ClientCommand& command);

}  // namespace percept::testing
