#pragma once
// The server's replies to commands in both wire formats: the hello a client
// gets first, acknowledgements, pongs and errors (docs/network.md). Text
// replies end in a newline; Protobuf ones are ServerMessages, length-prefixed
// for a stream or bare for a datagram.

#include <cstdint>
#include <string>
#include <string_view>

#include "error/parse_error.hpp"
#include "time/monotonic.hpp"

namespace percept::net {

enum class Wire { kText, kProtoStream, kProtoDatagram };

std::string hello_reply(Wire wire, std::uint32_t robot_id);
std::string ack_reply(Wire wire, std::string_view command);
std::string pong_reply(Wire wire, std::uint64_t nonce, std::int64_t t_client_us, Micros t_server_us);
std::string error_reply(Wire wire, std::string_view code, std::string_view message);
inline std::string error_reply(Wire wire, const ParseError& e) { return error_reply(wire, e.code, e.message); }

}  // namespace percept::net
