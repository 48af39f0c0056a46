#pragma once
// Client commands (docs/network.md) as ClientCommand messages, and their
// bytes on either wire: varint-delimited Protobuf or one text line.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "client/wire.hpp"
#include "percept.pb.h"
#include "time/monotonic.hpp"

namespace percept::client {

v1::ClientCommand subscribe_command(const v1::Subscribe& subscription);
v1::ClientCommand unsubscribe_command();
// `token`: perceptd's net.head_token when it has one; empty: none.
v1::ClientCommand head_command(double pan_deg, double tilt_deg, std::string_view token = {});
v1::ClientCommand ping_command(std::uint64_t nonce, Micros t_client_us);

// The text form, one line without its newline, e.g.
// (subscribe (format grouped) (kinds ball goal) (rate 10.00)).
// Only the clauses that differ from the default subscription are written.
std::string to_text(const v1::ClientCommand& command);

// On a TCP stream: delimited Protobuf, or the text line and "\n".
std::string encode_stream(const v1::ClientCommand& command, Wire wire);
// In one datagram: the bare Protobuf message, or the text line.
std::string encode_datagram(const v1::ClientCommand& command, Wire wire);

// Text names of formats: proto, grouped, literal ("" for unspecified).
std::string_view format_name(v1::Format format);
std::optional<v1::Format> format_from_name(std::string_view name);

// "ball,goal" -> {BALL, GOAL}; nullopt names the first unknown kind in `bad`.
std::optional<std::vector<v1::ObjectKind>> parse_kinds(std::string_view list, std::string* bad = nullptr);

}  // namespace percept::client
