#pragma once
// Client: a blocking connection to one perceptd over TCP, in either wire
// format (docs/network.md). It reads the hello, sends commands and waits for
// each one's reply, and hands out frames as v1::Frame whichever format
// carried them. When perceptd goes away it reconnects with exponential
// backoff and sends the standing subscription (or unsubscribe) again.
// One thread at a time may use a Client.
//
//   client::ClientOptions options;  // localhost:5510, Protobuf
//   client::Client c(options);
//   if (auto hello = c.connect(2s); !hello) { ... hello.error().code ... }
//   c.subscribe(subscription);
//   while (auto frame = c.next_frame(100ms)) { ... }

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "client/endpoint.hpp"
#include "client/ping.hpp"
#include "client/wire.hpp"
#include "error/result.hpp"
#include "percept.pb.h"
#include "time/monotonic.hpp"

namespace percept::client {

using Duration = std::chrono::steady_clock::duration;

struct ClientOptions {
  Endpoint server{"localhost", kProtoPort};
  Wire wire = Wire::kProto;
  bool reconnect = true;            // reconnect when the connection goes
  double backoff_min_s = 0.1;       // first wait between attempts
  double backoff_max_s = 5.0;       // longest wait between attempts
  double connect_timeout_s = 2.0;   // one attempt: resolve, connect, hello
  double reply_timeout_s = 2.0;     // a command's reply
  double udp_lease_s = 10.0;        // perceptd's net.udp_lease_s: a UDP subscription is renewed at a third of it
  std::size_t max_message_bytes = 1u << 20;  // one message or text line
  std::size_t max_pending_frames = 1024;     // frames kept while waiting for a reply
};

struct ClientStats {
  std::uint64_t connects = 0;       // connections that got a hello
  std::uint64_t reconnects = 0;     // of those, the ones after the first
  std::uint64_t disconnects = 0;
  std::uint64_t frames = 0;
  std::uint64_t bad_messages = 0;   // messages or lines that did not decode
  std::uint64_t dropped_frames = 0; // over max_pending_frames while waiting for a reply
  std::uint64_t renewals = 0;       // UDP subscriptions renewed
  std::uint64_t bytes_received = 0;
};

class Client {
 public:
  explicit Client(ClientOptions options);
  ~Client();
  Client(Client&&) noexcept;
  Client& operator=(Client&&) noexcept;

  // Connects and reads the hello, retrying with backoff until `timeout` when
  // reconnect is on. Errors: connect_failed, timeout, disconnected, or the
  // error perceptd sent instead of a hello.
  Result<v1::Hello> connect(Duration timeout);
  bool connected() const;
  // The hello of the current (or last) connection.
  const v1::Hello& hello() const;

  // Each sends one command and waits for its reply; frames that arrive
  // meanwhile are kept for next_frame(), but for subscribe and unsubscribe,
  // whose frames before the ack were sent for the subscription before. An
  // error perceptd sends (code and message) comes back as the error.
  // subscribe/unsubscribe stand: they are sent again after a reconnect; a UDP
  // subscription is renewed by next_*().
  Result<v1::Ack> subscribe(const v1::Subscribe& subscription);
  Result<v1::Ack> unsubscribe();
  Result<v1::Ack> head(double pan_deg, double tilt_deg, std::string_view token = {});
  Result<PingResult> ping();

  // The next frame, waiting at most `timeout` (reconnecting meanwhile when
  // the connection went); nullopt when none came.
  std::optional<v1::Frame> next_frame(Duration timeout);
  // The next message of any kind: frames, and replies no command waited for.
  std::optional<v1::ServerMessage> next_message(Duration timeout);

  // Host monotonic time when the last message returned was received.
  Micros last_receipt_us() const;
  // The last problem: an unasked error from perceptd, a message that did not
  // decode, a lost connection or a failed attempt.
  std::optional<ParseError> last_error() const;
  ClientStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace percept::client
