#pragma once
// Internal: one TCP connection to perceptd in one wire format, with
// blocking, deadline-bounded open, send and receive.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "client/blocking_io.hpp"
#include "client/endpoint.hpp"
#include "client/message_decoder.hpp"
#include "error/parse_error.hpp"
#include "time/monotonic.hpp"

namespace percept::client::detail {

// What a receive gave.
struct Incoming {
  enum class Kind { kMessage, kBadMessage, kTimeout, kClosed };
  Kind kind = Kind::kTimeout;
  v1::ServerMessage message;  // kMessage
  ParseError error;           // kBadMessage, kClosed: why
};

class Connection {
 public:
  Connection(asio::io_context& io, Wire wire, std::size_t max_message_bytes);

  // Resolves and connects; the error says why not (code "connect_failed" or "timeout").
  std::optional<ParseError> open(const Endpoint& endpoint, Clock::time_point deadline);
  void close();
  bool is_open() const { return socket_.is_open(); }

  // Writes all of `bytes`; an error closes the connection.
  std::optional<ParseError> send(std::string_view bytes, Clock::time_point deadline);
  // The next message, waiting until `deadline`. kClosed: the connection is closed.
  Incoming receive(Clock::time_point deadline);

  // Host monotonic time when the bytes completing the last message arrived.
  Micros last_receipt_us() const { return last_receipt_us_; }
  std::uint64_t bytes_received() const { return bytes_received_; }

 private:
  Incoming closed(std::string code, std::string message);

  asio::io_context& io_;
  Wire wire_;
  std::size_t max_message_bytes_;
  asio::ip::tcp::socket socket_;
  MessageDecoder decoder_;
  std::vector<char> buffer_;
  Micros last_read_us_ = 0;
  Micros last_receipt_us_ = 0;
  std::uint64_t bytes_received_ = 0;
};

}  // namespace percept::client::detail
