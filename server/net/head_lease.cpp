#include "net/head_lease.hpp"

namespace percept::net {

std::string_view HeadLease::request(std::uint64_t client, std::string_view token, Micros now) {
  if (!token_.empty() && token != token_) return kErrBadToken;
  if (holder_ && *holder_ != client && now < expires_us_) return kErrNotController;
  holder_ = client;
  expires_us_ = now + lease_us_;
  return {};
}

void HeadLease::release(std::uint64_t client) {
  if (holder_ == client) holder_.reset();
}

std::optional<std::uint64_t> HeadLease::holder(Micros now) const {
  if (holder_ && now < expires_us_) return holder_;
  return std::nullopt;
}

}  // namespace percept::net
