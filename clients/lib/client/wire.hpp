#pragma once
// The two TCP wire formats perceptd serves and its default ports
// (docs/network.md).

#include <cstdint>
#include <optional>
#include <string_view>

namespace percept::client {

// kProto: varint-delimited ServerMessage/ClientCommand; kText: one s-expression a line.
enum class Wire { kProto, kText };

inline constexpr std::uint16_t kProtoPort = 5510;
inline constexpr std::uint16_t kTextPort = 5511;
inline constexpr std::uint16_t kUdpCommandPort = 5512;
inline constexpr std::uint16_t kMulticastPort = 5513;
inline constexpr std::string_view kMulticastGroup = "239.255.80.67";

inline std::uint16_t default_port(Wire wire) { return wire == Wire::kProto ? kProtoPort : kTextPort; }

inline std::optional<Wire> wire_from_name(std::string_view name) {
  if (name == "proto") return Wire::kProto;
  if (name == "text") return Wire::kText;
  return std::nullopt;
}

inline std::string_view wire_name(Wire wire) { return wire == Wire::kProto ? "proto" : "text"; }

}  // namespace percept::client
