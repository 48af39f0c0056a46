#pragma once
// Server messages out of a TCP byte stream of either wire, and out of one
// datagram. Both give v1::ServerMessage, so frames are the same v1::Frame
// whichever format carried them.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "client/wire.hpp"
#include "delimited/delimited.hpp"
#include "error/result.hpp"
#include "percept.pb.h"

namespace percept::client {

class MessageDecoder {
 public:
  // `max_message_bytes` bounds one Protobuf message or one text line.
  explicit MessageDecoder(Wire wire, std::size_t max_message_bytes = 1u << 20);

  void feed(std::string_view bytes);
  // The next whole message, or nullopt when more bytes are needed. An error
  // is one bad message and the stream goes on, unless failed().
  std::optional<Result<v1::ServerMessage>> next();
  // The stream cannot go on (a corrupt length prefix or an oversized
  // Protobuf message): the connection should be closed.
  bool failed() const;
  Wire wire() const { return wire_; }

 private:
  std::optional<Result<v1::ServerMessage>> next_line();

  Wire wire_;
  std::size_t max_bytes_;
  delimited::Decoder proto_;
  std::string text_;         // text bytes not yet split into lines
  bool skipping_ = false;    // inside a line that went over the limit
};

// One datagram: a bare ServerMessage, or a text line when it starts with '('.
Result<v1::ServerMessage> decode_datagram(std::string_view datagram);

}  // namespace percept::client
