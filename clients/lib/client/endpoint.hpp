#pragma once
// A host and port as a person types them: HOST, HOST:PORT, [V6]:PORT.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace percept::client {

struct Endpoint {
  std::string host;
  std::uint16_t port = 0;
  friend bool operator==(const Endpoint&, const Endpoint&) = default;
};

// "HOST", "HOST:PORT", "[::1]:PORT", "[::1]" or a bare IPv6 address ("::1",
// which keeps `default_port`). An empty host is "localhost". nullopt: a port
// that is not 1..65535, or unbalanced brackets.
std::optional<Endpoint> parse_endpoint(std::string_view text, std::uint16_t default_port);

// "host:port", with brackets around an IPv6 host.
std::string to_string(const Endpoint& endpoint);

}  // namespace percept::client
