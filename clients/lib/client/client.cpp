#include "client/client.hpp"

#include <deque>
#include <thread>

#include "client/backoff.hpp"
#include "client/commands.hpp"
#include "client/connection.hpp"

namespace percept::client {

using detail::Clock;
using detail::Incoming;

namespace {

ParseError error_of(const v1::Error& e) { return ParseError{e.code(), e.message(), 0}; }

Result<v1::Ack> expect_ack(Result<v1::ServerMessage> reply, std::string_view command) {
  if (!reply) return reply.error();
  if (!reply.value().has_ack()) {
    return ParseError{"unexpected_reply", "perceptd answered " + std::string(command) + " with something else", 0};
  }
  return reply.value().ack();
}

}  // namespace

struct Client::Impl {
  explicit Impl(ClientOptions o)
      : options(std::move(o)), connection(io, options.wire, options.max_message_bytes),
        backoff(options.backoff_min_s, options.backoff_max_s) {}

  Result<v1::Hello> attempt(Clock::time_point deadline);
  bool ensure_connected(Clock::time_point deadline);
  Incoming receive(Clock::time_point deadline);
  Result<v1::ServerMessage> await_reply(Clock::time_point deadline);
  Result<v1::ServerMessage> exchange(const v1::ClientCommand& command);
  void restore_subscription();
  void keep_frame(v1::Frame frame);
  void fail(ParseError error) { last_error = std::move(error); }

  ClientOptions options;
  detail::asio::io_context io;
  detail::Connection connection;
  Backoff backoff;
  Clock::time_point next_attempt{};  // earliest time of the next attempt
  v1::Hello hello;
  std::optional<v1::ClientCommand> standing;  // the last subscribe or unsubscribe
  bool restore_needed = false;                // `standing` not yet sent on this connection
  Clock::time_point subscribed_at{};
  std::deque<std::pair<v1::Frame, Micros>> pending;  // frames that came while waiting for a reply
  std::uint64_t next_nonce = 1;
  ClientStats stats;
  std::optional<ParseError> last_error;
  Micros last_receipt_us = 0;
};

// One attempt: connect and read the hello.
Result<v1::Hello> Client::Impl::attempt(Clock::time_point deadline) {
  if (auto error = connection.open(options.server, deadline)) return *error;
  while (true) {
    auto in = connection.receive(deadline);
    if (in.kind == Incoming::Kind::kTimeout) {
      connection.close();
      return ParseError{"timeout", "no hello from " + to_string(options.server), 0};
    }
    if (in.kind == Incoming::Kind::kClosed) return in.error;
    if (in.kind == Incoming::Kind::kBadMessage) continue;
    if (in.message.has_error()) {
      connection.close();
      return error_of(in.message.error());
    }
    if (!in.message.has_hello()) continue;  // frames cannot come before the hello
    hello = in.message.hello();
    if (stats.connects++ > 0) ++stats.reconnects;
    backoff.reset();
    restore_needed = standing.has_value();
    return hello;
  }
}

// Connected by `deadline`? Retries with backoff when reconnect is on.
bool Client::Impl::ensure_connected(Clock::time_point deadline) {
  while (!connection.is_open()) {
    if (!options.reconnect && stats.connects > 0) return false;
    const auto start = std::min(next_attempt, deadline);
    if (start > Clock::now()) std::this_thread::sleep_until(start);
    if (Clock::now() >= deadline) return false;
    const auto limit = std::min(deadline, Clock::now() + detail::seconds(options.connect_timeout_s));
    auto result = attempt(limit);
    if (result) return true;
    fail(result.error());
    next_attempt = Clock::now() + backoff.next();
    if (!options.reconnect) return false;
  }
  return true;
}

Incoming Client::Impl::receive(Clock::time_point deadline) {
  auto in = connection.receive(deadline);
  stats.bytes_received = connection.bytes_received();
  if (in.kind == Incoming::Kind::kClosed) {
    ++stats.disconnects;
    fail(in.error);
    next_attempt = Clock::now();  // the first attempt at once, then backing off
  } else if (in.kind == Incoming::Kind::kBadMessage) {
    ++stats.bad_messages;
    fail(in.error);
  }
  return in;
}

void Client::Impl::keep_frame(v1::Frame frame) {
  ++stats.frames;
  if (pending.size() >= options.max_pending_frames) {
    pending.pop_front();
    ++stats.dropped_frames;
  }
  pending.emplace_back(std::move(frame), connection.last_receipt_us());
}

// The next reply (ack, pong or error); frames meanwhile are kept.
Result<v1::ServerMessage> Client::Impl::await_reply(Clock::time_point deadline) {
  while (true) {
    auto in = receive(deadline);
    switch (in.kind) {
      case Incoming::Kind::kTimeout:
        return ParseError{"timeout", "no reply from perceptd in time", 0};
      case Incoming::Kind::kClosed:
        return in.error;
      case Incoming::Kind::kBadMessage:
        continue;
      case Incoming::Kind::kMessage:
        break;
    }
    if (in.message.has_frame()) {
      keep_frame(std::move(*in.message.mutable_frame()));
    } else if (in.message.has_error()) {
      return error_of(in.message.error());
    } else if (!in.message.has_hello()) {
      return std::move(in.message);
    }
  }
}

// Sends `command` (connecting first if need be) and waits for its reply.
Result<v1::ServerMessage> Client::Impl::exchange(const v1::ClientCommand& command) {
  const auto deadline = Clock::now() + detail::seconds(options.reply_timeout_s);
  if (!ensure_connected(deadline)) {
    return last_error.value_or(ParseError{"disconnected", "not connected to perceptd", 0});
  }
  const bool standing_command = command.has_subscribe() || command.has_unsubscribe();
  if (restore_needed && !standing_command) restore_subscription();
  if (standing_command) {
    restore_needed = false;
    subscribed_at = Clock::now();
  }
  if (auto error = connection.send(encode_stream(command, options.wire), deadline)) {
    ++stats.disconnects;
    next_attempt = Clock::now();
    fail(*error);
    return *error;
  }
  return await_reply(deadline);
}

// Sends the standing subscription again: after a reconnect, or to renew a UDP lease.
void Client::Impl::restore_subscription() {
  if (!standing) return;
  const bool renewal = !restore_needed;
  auto reply = exchange(*standing);
  if (!reply) {
    fail(reply.error());
  } else if (renewal) {
    ++stats.renewals;
  } else {
    pending.clear();  // a new connection's frames before the ack had the default subscription
  }
}

Client::Client(ClientOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Client::~Client() = default;
Client::Client(Client&&) noexcept = default;
Client& Client::operator=(Client&&) noexcept = default;

Result<v1::Hello> Client::connect(Duration timeout) {
  if (impl_->connection.is_open()) return impl_->hello;
  if (impl_->ensure_connected(Clock::now() + timeout)) return impl_->hello;
  return impl_->last_error.value_or(ParseError{"timeout", "not connected in time", 0});
}

bool Client::connected() const { return impl_->connection.is_open(); }
const v1::Hello& Client::hello() const { return impl_->hello; }

// Frames that came before a subscription's ack were sent for the one before it: dropped.
Result<v1::Ack> Client::subscribe(const v1::Subscribe& subscription) {
  impl_->standing = subscribe_command(subscription);
  auto ack = expect_ack(impl_->exchange(*impl_->standing), "subscribe");
  if (ack) impl_->pending.clear();
  return ack;
}

Result<v1::Ack> Client::unsubscribe() {
  impl_->standing = unsubscribe_command();
  auto ack = expect_ack(impl_->exchange(*impl_->standing), "unsubscribe");
  if (ack) impl_->pending.clear();
  return ack;
}

Result<v1::Ack> Client::head(double pan_deg, double tilt_deg, std::string_view token) {
  return expect_ack(impl_->exchange(head_command(pan_deg, tilt_deg, token)), "head");
}

Result<PingResult> Client::ping() {
  const std::uint64_t nonce = impl_->next_nonce++;
  const Micros t_send = monotonic_now_us();
  auto reply = impl_->exchange(ping_command(nonce, t_send));
  if (!reply) return reply.error();
  if (!reply.value().has_pong() || reply.value().pong().nonce() != nonce) {
    return ParseError{"unexpected_reply", "perceptd answered ping " + std::to_string(nonce) + " with something else", 0};
  }
  return ping_result(reply.value().pong(), t_send, impl_->connection.last_receipt_us());
}

std::optional<v1::Frame> Client::next_frame(Duration timeout) {
  const auto deadline = Clock::now() + timeout;
  while (true) {
    auto message = next_message(std::max(Duration::zero(), deadline - Clock::now()));
    if (!message) return std::nullopt;
    if (message->has_frame()) return std::move(*message->mutable_frame());
  }
}

std::optional<v1::ServerMessage> Client::next_message(Duration timeout) {
  auto& d = *impl_;
  const auto deadline = Clock::now() + timeout;
  while (true) {
    if (!d.pending.empty()) {
      v1::ServerMessage out;
      *out.mutable_frame() = std::move(d.pending.front().first);
      d.last_receipt_us = d.pending.front().second;
      d.pending.pop_front();
      return out;
    }
    const bool udp = d.standing && d.standing->has_subscribe() && d.standing->subscribe().transport() == v1::UDP;
    const bool lease_due = udp && Clock::now() >= d.subscribed_at + detail::seconds(d.options.udp_lease_s / 3);
    if (d.connection.is_open() && (d.restore_needed || lease_due)) d.restore_subscription();
    if (!d.pending.empty()) continue;
    if (!d.ensure_connected(deadline)) return std::nullopt;
    if (d.restore_needed) continue;
    auto in = d.receive(deadline);
    if (in.kind == Incoming::Kind::kTimeout) return std::nullopt;
    if (in.kind != Incoming::Kind::kMessage) continue;
    d.last_receipt_us = d.connection.last_receipt_us();
    if (in.message.has_frame()) ++d.stats.frames;
    if (in.message.has_hello()) d.hello = in.message.hello();
    if (in.message.has_error()) d.fail(error_of(in.message.error()));
    return std::move(in.message);
  }
}

Micros Client::last_receipt_us() const { return impl_->last_receipt_us; }
std::optional<ParseError> Client::last_error() const { return impl_->last_error; }
ClientStats Client::stats() const { return impl_->stats; }

}  // namespace percept::client
