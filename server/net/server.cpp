#include "net/server.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "net/replies.hpp"

namespace percept::net {

namespace asio = boost::asio;
using asio::ip::tcp;

namespace {

Micros seconds_us(double s) { return static_cast<Micros>(s * 1e6); }

}  // namespace

Server::Server(asio::io_context& io, NetConfig config, std::uint32_t robot_id, HeadHandler head)
    : io_(io),
      config_(std::move(config)),
      robot_id_(robot_id),
      head_(std::move(head)),
      lease_(seconds_us(config_.head_lease_s), config_.head_token),
      pool_(std::max(1u, config_.fanout_threads)),
      sweep_timer_(io) {}

Server::~Server() { stop(); }

std::uint16_t Server::listen(std::uint32_t port, Wire wire) {
  const auto address = resolve_bind_address(config_.bind_address);
  auto l = std::make_unique<Listener>();
  l->wire = wire;
  l->acceptor = std::make_unique<tcp::acceptor>(io_);
  const tcp::endpoint at(address, static_cast<std::uint16_t>(port));
  try {
    l->acceptor->open(at.protocol());
    l->acceptor->set_option(tcp::acceptor::reuse_address(true));
    if (address.is_v6()) l->acceptor->set_option(asio::ip::v6_only(false));
    l->acceptor->bind(at);
    l->acceptor->listen(asio::socket_base::max_listen_connections);
  } catch (const boost::system::system_error& e) {
    throw std::runtime_error(fmt::format("cannot listen on TCP {}:{} ({}): {}", address.to_string(), port,
                                         wire == Wire::kText ? "net.text_port" : "net.proto_port",
                                         e.code().message()));
  }
  const std::uint16_t bound = l->acceptor->local_endpoint().port();
  accept(*l);
  listeners_.push_back(std::move(l));
  return bound;
}

void Server::start() {
  proto_port_ = listen(config_.proto_port, Wire::kProtoStream);
  text_port_ = listen(config_.text_port, Wire::kText);
  udp_ = std::make_unique<UdpFanout>(
      io_, config_, [this](Wire wire, const Command& c, const asio::ip::udp::endpoint& from) {
        return handle(0, wire, c, &from);
      });
  udp_->start(resolve_bind_address(config_.bind_address));
  sweep();
}

void Server::stop() {
  if (stopped_) return;
  stopped_ = true;
  boost::system::error_code ec;
  for (auto& l : listeners_) l->acceptor->close(ec);
  sweep_timer_.cancel();
  auto sessions = std::move(sessions_);
  for (auto& [id, s] : sessions) s->close("server_stopping");
  if (udp_) udp_->stop();
}

std::uint16_t Server::udp_port() const { return udp_ ? udp_->port() : 0; }

void Server::accept(Listener& l) {
  l.acceptor->async_accept([this, &l](boost::system::error_code ec, tcp::socket socket) {
    if (ec == asio::error::operation_aborted || stopped_) return;
    if (!ec) {
      ++connections_;
      if (sessions_.size() >= config_.max_clients) {
        ++refused_;
        const std::string reply =
            error_reply(l.wire, kErrTooManyClients, fmt::format("{} clients already (net.max_clients)", sessions_.size()));
        socket.non_blocking(true, ec);
        asio::write(socket, asio::buffer(reply), ec);
        socket.close(ec);
      } else {
        auto s = std::make_shared<Session>(*this, std::move(socket), l.wire, next_id_++);
        sessions_.emplace(s->id(), s);
        clients_ = sessions_.size();
        spdlog::debug("net client_connected id={} peer={}", s->id(), s->figures().peer);
        s->start();
      }
    }
    accept(l);
  });
}

std::string Server::handle(std::uint64_t client, Wire wire, const Command& c, const asio::ip::udp::endpoint* sender) {
  if (const auto* s = std::get_if<SubscribeCommand>(&c)) {
    if (s->udp || sender) {
      std::string message;
      const std::string_view err = udp_->subscribe(*s, sender, message);
      if (!err.empty()) return error_reply(wire, err, message);
    }
  } else if (std::holds_alternative<UnsubscribeCommand>(c) && sender) {
    udp_->unsubscribe(*sender);
  } else if (const auto* h = std::get_if<HeadCommand>(&c)) {
    ++head_commands_;
    if (sender) return error_reply(wire, kErrBadArgument, "head commands come over TCP (the lease is per connection)");
    const std::string_view err = lease_.request(client, h->token, monotonic_now_us());
    if (err == kErrBadToken) return error_reply(wire, err, "the head command's token is not net.head_token");
    if (err == kErrNotController) {
      return error_reply(wire, err, fmt::format("client {} holds the head; its lease lapses {} s after its last "
                                                "head command", *lease_.holder(monotonic_now_us()), config_.head_lease_s));
    }
    const std::string_view moved = head_ ? head_(h->pan_deg, h->tilt_deg) : kErrNoLink;
    if (!moved.empty()) return error_reply(wire, moved, "perceptd has no firmware link to move the head with");
  } else if (const auto* f = std::get_if<CaptureFloorCommand>(&c)) {
    if (sender) return error_reply(wire, kErrBadArgument, "capture_floor comes over TCP (the lease is per connection)");
    const std::string_view err = lease_.request(client, f->token, monotonic_now_us());
    if (!err.empty()) return error_reply(wire, err, "capture_floor needs the head's lease (net.head_token, one controller)");
    const std::string_view started = floor_ ? floor_() : kErrNoFreeSpace;
    if (!started.empty()) return error_reply(wire, started, "free space is off (free_space.enabled) or has no camera");
  } else if (const auto* p = std::get_if<PingCommand>(&c)) {
    return pong_reply(wire, p->nonce, p->t_client_us, monotonic_now_us());
  }
  return ack_reply(wire, command_name(c));
}

void Server::session_closed(std::uint64_t id, std::string_view reason) {
  lease_.release(id);
  const auto it = sessions_.find(id);
  if (it == sessions_.end()) return;
  const auto& f = it->second->figures();
  if (reason == "stalled") {
    spdlog::warn("net client_stalled id={} peer={} frames_sent={} frames_dropped={}", id, f.peer, f.frames_sent,
                 f.frames_dropped);
  } else {
    spdlog::debug("net client_closed id={} peer={} reason={}", id, f.peer, reason);
  }
  sessions_.erase(it);  // Session::close tells us in a handler of its own, never inside the session's
  clients_ = sessions_.size();
}

void Server::publish(v1::Frame frame) {
  auto shared = std::make_shared<v1::Frame>(std::move(frame));
  asio::post(io_, [this, shared] {
    if (stopped_) return;
    shared->set_t_sent_us(monotonic_now_us());
    fan_out(shared);
  });
}

void Server::fan_out(std::shared_ptr<const v1::Frame> frame) {
  ++frames_;
  FrameEncodings encodings(std::move(frame));
  std::vector<std::shared_ptr<Session>> targets;
  targets.reserve(sessions_.size());
  for (const auto& [id, s] : sessions_) {
    const auto view = s->wants();
    if (!view) continue;
    if (!config_.naive_fanout) encodings.get(view->first, view->second);  // each view encoded once, before the shares
    targets.push_back(s);
  }
  pool_.run(targets.size(), [&](std::size_t i) { targets[i]->offer(encodings); });
  udp_->send(encodings);
  encodings_ += encodings.encodings();
}

void Server::sweep() {
  sweep_timer_.expires_after(std::chrono::milliseconds(250));
  sweep_timer_.async_wait([this](boost::system::error_code ec) {
    if (ec || stopped_) return;
    const Micros before = monotonic_now_us() - seconds_us(config_.stall_timeout_s);
    std::vector<std::shared_ptr<Session>> stalled;
    for (const auto& [id, s] : sessions_) {
      if (s->stalled_since(before)) stalled.push_back(s);
    }
    for (const auto& s : stalled) {
      ++stalled_;
      s->close("stalled");
    }
    sweep();
  });
}

ServerFigures Server::figures() const {
  ServerFigures f;
  f.clients = clients_;
  f.connections = connections_;
  f.refused = refused_;
  f.stalled = stalled_;
  f.frames = frames_;
  f.encodings = encodings_;
  f.drops = drops_;
  f.bad_commands = bad_commands_;
  f.head_commands = head_commands_;
  if (udp_) f.udp = udp_->figures();
  return f;
}

std::vector<SessionFigures> Server::sessions() const {
  std::vector<SessionFigures> out;
  for (const auto& [id, s] : sessions_) out.push_back(s->figures());
  return out;
}

}  // namespace percept::net
