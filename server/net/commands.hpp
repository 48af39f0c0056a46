#pragma once
// Client commands (docs/network.md), read from either wire format into one
// form: a text line `(subscribe ...)` and a Protobuf ClientCommand give the
// same Command. Bad input is a ParseError with the code a client gets back.

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "error/result.hpp"
#include "percept.pb.h"
#include "sexp/limits.hpp"

namespace percept::net {

// What a frame's encoding depends on: sessions with equal views share one
// encoded buffer.
struct View {
  v1::Format format = v1::SEXP;
  std::uint32_t kinds_mask = 0;  // bit k set: ObjectKind k wanted; 0: every kind
  bool free_space = false;
  bool paper_keys_only = false;  // text formats: the paper's keys alone
  friend auto operator<=>(const View&, const View&) = default;
};

struct SubscribeCommand {
  View view;
  double max_rate_hz = 0;  // 0: every frame
  bool udp = false;
  std::string udp_host;  // empty: the sender's address (a command sent by UDP)
  std::uint16_t udp_port = 0;
};
struct UnsubscribeCommand {};
struct HeadCommand {
  double pan_deg = 0, tilt_deg = 0;
  std::string token;
};
struct PingCommand {
  std::uint64_t nonce = 0;
  std::int64_t t_client_us = 0;
};

struct CaptureFloorCommand {
  std::string token;
};

using Command = std::variant<SubscribeCommand, UnsubscribeCommand, HeadCommand, PingCommand, CaptureFloorCommand>;

inline constexpr std::string_view kErrUnknownCommand = "unknown_command";
inline constexpr std::string_view kErrBadArgument = "bad_argument";

// One text line (without its newline).
Result<Command> parse_text_command(std::string_view line, const sexp::Limits& limits);
Result<Command> from_proto(const v1::ClientCommand& command);
// "subscribe", "unsubscribe", "head", "ping" or "capture_floor": the name acknowledged.
std::string_view command_name(const Command& command);

}  // namespace percept::net
