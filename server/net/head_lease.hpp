#pragma once
// HeadLease: who may move the head. The first client to send a head command
// holds it; it lapses `lease_us` after that client's last head command, or
// at once when it leaves. With a token set, every head command must carry it.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "time/monotonic.hpp"

namespace percept::net {

inline constexpr std::string_view kErrNotController = "not_controller";
inline constexpr std::string_view kErrBadToken = "bad_token";

class HeadLease {
 public:
  HeadLease(Micros lease_us, std::string token) : lease_us_(lease_us), token_(std::move(token)) {}

  // Empty when `client` may move the head now (it then holds the lease), else
  // the error code (kErrBadToken, kErrNotController).
  std::string_view request(std::uint64_t client, std::string_view token, Micros now);
  void release(std::uint64_t client);
  std::optional<std::uint64_t> holder(Micros now) const;

 private:
  Micros lease_us_;
  std::string token_;
  std::optional<std::uint64_t> holder_;
  Micros expires_us_ = 0;
};

}  // namespace percept::net
