#include "client/ping.hpp"

namespace percept::client {

PingResult ping_result(const v1::Pong& pong, Micros t_send_us, Micros t_receive_us) {
  PingResult r;
  r.nonce = pong.nonce();
  r.rtt_us = t_receive_us - t_send_us;
  r.t_server_us = pong.t_server_us();
  // The midpoint without overflow; rounds towards t_send like (a + b) / 2 would for positive times.
  r.offset_us = pong.t_server_us() - (t_send_us + r.rtt_us / 2);
  return r;
}

}  // namespace percept::client
