#include "net/udp_fanout.hpp"

#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "delimited/delimited.hpp"
#include "net/replies.hpp"

namespace percept::net {

namespace asio = boost::asio;
using asio::ip::udp;

UdpFanout::UdpFanout(asio::io_context& io, const NetConfig& config, CommandHandler handler)
    : config_(config), handler_(std::move(handler)), socket_(io) {}

void UdpFanout::start(const asio::ip::address& bind) {
  const udp::endpoint at(bind, static_cast<std::uint16_t>(config_.udp_port));
  try {
    socket_.open(at.protocol());
    if (bind.is_v6()) socket_.set_option(asio::ip::v6_only(false));
    socket_.bind(at);
    socket_.non_blocking(true);
  } catch (const boost::system::system_error& e) {
    throw std::runtime_error(fmt::format("cannot bind UDP {}:{} (net.udp_port): {}", bind.to_string(),
                                         config_.udp_port, e.code().message()));
  }
  port_ = socket_.local_endpoint().port();
  if (config_.multicast.enabled) {
    const auto& m = config_.multicast;
    try {
      multicast_group_ = udp::endpoint(asio::ip::make_address(m.group), static_cast<std::uint16_t>(m.port));
      multicast_ = std::make_unique<udp::socket>(socket_.get_executor(), udp::v4());
      multicast_->set_option(asio::ip::multicast::hops(static_cast<int>(m.ttl)));
      multicast_->set_option(asio::ip::multicast::enable_loopback(true));
      if (!m.interface_address.empty()) {
        multicast_->set_option(asio::ip::multicast::outbound_interface(asio::ip::make_address_v4(m.interface_address)));
      }
      multicast_->non_blocking(true);
    } catch (const std::exception& e) {
      throw std::runtime_error(fmt::format("cannot open multicast {}:{} (net.multicast.*): {}", m.group, m.port,
                                           e.what()));
    }
  }
  receive();
}

void UdpFanout::stop() {
  boost::system::error_code ec;
  socket_.close(ec);
  if (multicast_) multicast_->close(ec);
}

void UdpFanout::receive() {
  socket_.async_receive_from(asio::buffer(buf_), sender_, [this](boost::system::error_code ec, std::size_t n) {
    if (ec == asio::error::operation_aborted || !socket_.is_open()) return;
    if (!ec) {
      ++figures_.commands;
      const std::string_view bytes(buf_.data(), n);
      const bool text = !bytes.empty() && (bytes.front() == '(' || bytes.front() == ' ');
      Result<Command> parsed = ParseError{};
      if (text) {
        std::string_view line = bytes;
        while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
        parsed = parse_text_command(line, config_.command_limits());
      } else {
        v1::ClientCommand c;
        if (n > config_.max_command_bytes) {
          parsed = ParseError{std::string(delimited::kErrTooLarge), "a command datagram over net.max_command_bytes", 0};
        } else if (!c.ParseFromArray(buf_.data(), static_cast<int>(n))) {
          parsed = ParseError{std::string(delimited::kErrBadMessage), "not a ClientCommand", 0};
        } else {
          parsed = from_proto(c);
        }
      }
      const Wire wire = text ? Wire::kText : Wire::kProtoDatagram;
      std::string reply;
      if (!parsed) {
        ++figures_.bad_commands;
        reply = error_reply(wire, parsed.error());
      } else {
        reply = handler_(wire, parsed.value(), sender_);
      }
      boost::system::error_code send_ec;
      socket_.send_to(asio::buffer(reply), sender_, 0, send_ec);
    }
    receive();
  });
}

std::string_view UdpFanout::subscribe(const SubscribeCommand& s, const udp::endpoint* sender, std::string& message) {
  udp::endpoint to;
  if (s.udp_host.empty() && sender) {
    to = udp::endpoint(sender->address(), s.udp_port ? s.udp_port : sender->port());
  } else {
    boost::system::error_code ec;
    const auto address = asio::ip::make_address(s.udp_host == "localhost" ? "127.0.0.1" : s.udp_host, ec);
    if (ec || s.udp_port == 0) {
      message = fmt::format("'{}' port {} is not an address to send to (a numeric IPv4 or IPv6 address, or "
                            "localhost, and a port)", s.udp_host, s.udp_port);
      return kErrBadAddress;
    }
    to = udp::endpoint(address, s.udp_port);
  }
  if (socket_.local_endpoint().address().is_v4() && to.address().is_v6()) {
    message = "this server's UDP socket is IPv4 only";
    return kErrBadAddress;
  }
  if (socket_.local_endpoint().address().is_v6() && to.address().is_v4()) {
    to = udp::endpoint(asio::ip::make_address_v6(asio::ip::v4_mapped, to.address().to_v4()), to.port());
  }
  auto it = subs_.find(to);
  if (it == subs_.end() && subs_.size() >= config_.max_udp_subscriptions) {
    message = fmt::format("{} UDP subscriptions already (net.max_udp_subscriptions)", subs_.size());
    return kErrTooManySubscriptions;
  }
  if (it == subs_.end()) {
    it = subs_.emplace(to, Subscription{}).first;
    spdlog::info("net udp_subscribed to={}:{}", to.address().to_string(), to.port());
  }
  it->second.command = s;
  it->second.expires_us = monotonic_now_us() + static_cast<Micros>(config_.udp_lease_s * 1e6);
  figures_.subscriptions = subs_.size();
  return {};
}

UdpFigures UdpFanout::figures() const {
  const auto& c = figures_;
  return {c.subscriptions, c.lapsed, c.commands, c.bad_commands, c.sent, c.trimmed, c.too_large, c.send_errors,
          c.multicast_sent};
}

void UdpFanout::unsubscribe(const udp::endpoint& target) {
  subs_.erase(target);
  figures_.subscriptions = subs_.size();
}

void UdpFanout::send_one(udp::socket& socket, const udp::endpoint& to, FrameEncodings& f, const View& view) {
  Trim trim = Trim::kWhole;
  const Buffer b = f.datagram(view, config_.max_datagram_bytes, trim);
  if (trim == Trim::kTooLarge) {
    ++figures_.too_large;
    return;
  }
  if (trim != Trim::kWhole) ++figures_.trimmed;
  boost::system::error_code ec;
  socket.send_to(asio::buffer(*b), to, 0, ec);
  if (ec) {
    ++figures_.send_errors;
  } else if (&socket == multicast_.get()) {
    ++figures_.multicast_sent;
  } else {
    ++figures_.sent;
  }
}

void UdpFanout::send(FrameEncodings& f) {
  const Micros now = monotonic_now_us();
  const Micros t = f.frame().t_capture_us();
  for (auto it = subs_.begin(); it != subs_.end();) {
    if (now >= it->second.expires_us) {
      spdlog::info("net udp_lapsed to={}:{}", it->first.address().to_string(), it->first.port());
      ++figures_.lapsed;
      it = subs_.erase(it);
      continue;
    }
    auto& s = it->second;
    if (s.rate.pass(t, s.command.max_rate_hz)) send_one(socket_, it->first, f, s.command.view);
    ++it;
  }
  figures_.subscriptions = subs_.size();
  if (multicast_) send_one(*multicast_, multicast_group_, f, View{v1::PROTOBUF, 0, false, false});
}

}  // namespace percept::net
