#pragma once
// What a ping tells: the round trip and the offset of perceptd's clock from
// ours, offset = t_server - (t_send + t_receive) / 2 (docs/network.md).

#include <cstdint>

#include "percept.pb.h"
#include "time/monotonic.hpp"

namespace percept::client {

struct PingResult {
  std::uint64_t nonce = 0;
  Micros rtt_us = 0;
  Micros offset_us = 0;    // add to our clock to get perceptd's
  Micros t_server_us = 0;  // perceptd's clock when it answered
};

PingResult ping_result(const v1::Pong& pong, Micros t_send_us, Micros t_receive_us);

}  // namespace percept::client
