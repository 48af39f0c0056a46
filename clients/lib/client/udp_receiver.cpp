#include "client/udp_receiver.hpp"

#include <vector>

#include "client/blocking_io.hpp"
#include "client/commands.hpp"
#include "client/message_decoder.hpp"

namespace percept::client {

using boost::system::error_code;
using detail::Clock;
namespace asio = detail::asio;
using udp = asio::ip::udp;

struct UdpReceiver::Impl {
  Impl() : socket(io), buffer(65536) {}

  std::optional<Result<v1::ServerMessage>> receive(Clock::time_point deadline);
  std::optional<ParseError> send_subscribe();
  void renew_if_due();

  asio::io_context io;
  udp::socket socket;
  std::vector<char> buffer;
  std::optional<udp::endpoint> server;  // where subscriptions go; none: multicast or subscribed elsewhere
  v1::ClientCommand subscribe_command;
  Wire command_wire = Wire::kProto;
  Clock::duration renew_every{};
  Clock::time_point renew_at{};
  UdpStats stats;
  Micros last_receipt_us = 0;
  std::optional<ParseError> last_error;
};

namespace {

ParseError socket_error(const std::string& what, const error_code& ec) {
  return ParseError{"socket_error", what + ": " + ec.message(), 0};
}

}  // namespace

UdpReceiver::UdpReceiver(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
UdpReceiver::~UdpReceiver() = default;
UdpReceiver::UdpReceiver(UdpReceiver&&) noexcept = default;
UdpReceiver& UdpReceiver::operator=(UdpReceiver&&) noexcept = default;

Result<UdpReceiver> UdpReceiver::open_unicast(std::uint16_t port, const std::string& bind_address) {
  auto impl = std::make_unique<Impl>();
  error_code ec;
  const auto address = asio::ip::make_address(bind_address, ec);
  if (ec) return socket_error("bad bind address " + bind_address, ec);
  const udp::endpoint local(address, port);
  impl->socket.open(local.protocol(), ec);
  if (!ec) detail::close_on_exec(impl->socket.native_handle());
  if (!ec) impl->socket.bind(local, ec);
  if (ec) return socket_error("cannot bind UDP " + bind_address + ":" + std::to_string(port), ec);
  return UdpReceiver(std::move(impl));
}

Result<UdpReceiver> UdpReceiver::open_multicast(const std::string& group, std::uint16_t port,
                                                const std::string& interface_address) {
  auto impl = std::make_unique<Impl>();
  error_code ec;
  const auto group_address = asio::ip::make_address(group, ec);
  if (ec || !group_address.is_multicast()) return ParseError{"bad_group", group + " is not a multicast address", 0};
  auto& s = impl->socket;
  s.open(group_address.is_v4() ? udp::v4() : udp::v6(), ec);
  if (!ec) detail::close_on_exec(s.native_handle());
  if (!ec) s.set_option(udp::socket::reuse_address(true), ec);  // other receivers of the group on this host
  if (!ec) s.bind(udp::endpoint(group_address.is_v4() ? udp::v4() : udp::v6(), port), ec);
  if (ec) return socket_error("cannot bind UDP port " + std::to_string(port), ec);
  if (interface_address.empty() || group_address.is_v6()) {
    s.set_option(asio::ip::multicast::join_group(group_address), ec);
  } else {
    const auto iface = asio::ip::make_address_v4(interface_address, ec);
    if (ec) return socket_error("bad interface address " + interface_address, ec);
    s.set_option(asio::ip::multicast::join_group(group_address.to_v4(), iface), ec);
  }
  if (ec) return socket_error("cannot join " + group, ec);
  return UdpReceiver(std::move(impl));
}

std::optional<ParseError> UdpReceiver::Impl::send_subscribe() {
  const std::string bytes = encode_datagram(subscribe_command, command_wire);
  error_code ec;
  socket.send_to(asio::buffer(bytes), *server, 0, ec);
  renew_at = Clock::now() + renew_every;
  if (ec) return socket_error("cannot send the subscription", ec);
  return std::nullopt;
}

void UdpReceiver::Impl::renew_if_due() {
  if (!server || Clock::now() < renew_at) return;
  ++stats.renewals;
  if (auto error = send_subscribe()) last_error = *error;
}

// One datagram by `deadline`, decoded; nullopt when none came.
std::optional<Result<v1::ServerMessage>> UdpReceiver::Impl::receive(Clock::time_point deadline) {
  error_code ec;
  std::size_t n = 0;
  udp::endpoint sender;
  detail::run_until(
      io, deadline,
      [&](bool& done) {
        socket.async_receive_from(asio::buffer(buffer), sender, [&](const error_code& e, std::size_t k) {
          ec = e;
          n = k;
          done = true;
        });
      },
      [&] {
        error_code ignored;
        socket.cancel(ignored);
      });
  if (ec == asio::error::operation_aborted) return std::nullopt;
  if (ec) return Result<v1::ServerMessage>(socket_error("receiving", ec));
  last_receipt_us = monotonic_now_us();
  ++stats.datagrams;
  return decode_datagram(std::string_view(buffer.data(), n));
}

Result<v1::Ack> UdpReceiver::subscribe(const Endpoint& server, v1::Subscribe subscription, Wire command_wire,
                                       Duration timeout, double lease_s) {
  auto& d = *impl_;
  const auto deadline = Clock::now() + timeout;
  udp::resolver resolver(d.io);
  error_code ec;
  const auto results = resolver.resolve(d.socket.local_endpoint().protocol(), server.host,
                                        std::to_string(server.port), ec);
  if (ec || results.empty()) return socket_error("cannot resolve " + to_string(server), ec);
  d.server = results.begin()->endpoint();
  subscription.set_transport(v1::UDP);
  subscription.set_udp_host("");
  subscription.set_udp_port(local_port());
  d.subscribe_command = subscribe_command(subscription);
  d.command_wire = command_wire;
  d.renew_every = detail::seconds(lease_s / 3);
  if (auto error = d.send_subscribe()) return *error;
  while (auto message = d.receive(deadline)) {
    if (!*message) {
      if (Clock::now() >= deadline) break;
      continue;
    }
    const auto& m = message->value();
    if (m.has_ack()) return m.ack();
    if (m.has_error()) return ParseError{m.error().code(), m.error().message(), 0};
  }
  return ParseError{"timeout", "no reply to the subscription from " + to_string(server), 0};
}

std::optional<v1::Frame> UdpReceiver::next_frame(Duration timeout) {
  const auto deadline = Clock::now() + timeout;
  while (true) {
    auto message = next_message(std::max(Duration::zero(), deadline - Clock::now()));
    if (!message) return std::nullopt;
    if (message->has_frame()) return std::move(*message->mutable_frame());
  }
}

std::optional<v1::ServerMessage> UdpReceiver::next_message(Duration timeout) {
  auto& d = *impl_;
  const auto deadline = Clock::now() + timeout;
  while (true) {
    d.renew_if_due();
    const auto until = d.server ? std::min(deadline, d.renew_at) : deadline;
    auto message = d.receive(until);
    if (!message) {
      if (Clock::now() >= deadline) return std::nullopt;
      continue;  // time to renew
    }
    if (!*message) {
      ++d.stats.bad_datagrams;
      d.last_error = message->error();
      if (Clock::now() >= deadline) return std::nullopt;
      continue;
    }
    auto& m = message->value();
    if (m.has_frame()) ++d.stats.frames;
    if (m.has_error()) d.last_error = ParseError{m.error().code(), m.error().message(), 0};
    return std::move(m);
  }
}

std::uint16_t UdpReceiver::local_port() const {
  error_code ec;
  return impl_->socket.local_endpoint(ec).port();
}

Micros UdpReceiver::last_receipt_us() const { return impl_->last_receipt_us; }
std::optional<ParseError> UdpReceiver::last_error() const { return impl_->last_error; }
UdpStats UdpReceiver::stats() const { return impl_->stats; }

}  // namespace percept::client
