#include "net/session.hpp"

#include <spdlog/spdlog.h>

#include "net/server.hpp"
#include "net/replies.hpp"

namespace percept::net {

namespace asio = boost::asio;

Session::Session(Server& server, asio::ip::tcp::socket socket, Wire wire, std::uint64_t id)
    : server_(server), socket_(std::move(socket)), decoder_(server.config().max_command_bytes) {
  figures_.id = id;
  figures_.wire = wire;
  boost::system::error_code ec;
  const auto peer = socket_.remote_endpoint(ec);
  figures_.peer = ec ? std::string("?") : peer.address().to_string() + ":" + std::to_string(peer.port());
  subscription_.view.format = wire == Wire::kText ? v1::SEXP : v1::PROTOBUF;
  socket_.set_option(asio::ip::tcp::no_delay(true), ec);
  socket_.non_blocking(true, ec);  // write() tries to send at once
  if (server.config().send_buffer_bytes) {
    socket_.set_option(asio::socket_base::send_buffer_size(static_cast<int>(server.config().send_buffer_bytes)), ec);
  }
}

void Session::start() {
  queue(std::make_shared<const std::string>(hello_reply(figures_.wire, server_.robot_id())), false);
  read();
}

void Session::read() {
  socket_.async_read_some(asio::buffer(read_buf_), [self = shared_from_this()](boost::system::error_code ec,
                                                                                 std::size_t n) {
    if (self->closed_) return;
    if (ec) {
      self->close(ec == asio::error::eof ? "client_closed" : "read_error");
      return;
    }
    if (self->figures_.wire == Wire::kText) {
      self->on_text(self->read_buf_.data(), n);
    } else {
      self->on_proto(self->read_buf_.data(), n);
    }
    if (self->closing_ || self->closed_) return;
    // A client that sends faster than it reads its replies is read no more
    // until they are out: TCP's flow control then holds it back.
    if (self->queue_.size() - self->queued_frames_ > kMaxPendingReplies) {
      self->read_paused_ = true;
      return;
    }
    self->read();
  });
}

void Session::on_text(const char* data, std::size_t n) {
  const sexp::Limits limits = server_.config().command_limits();
  for (std::size_t i = 0; i < n && !closing_; ++i) {
    if (data[i] != '\n') {
      if (skipping_line_) continue;
      if (line_.size() >= limits.max_input_bytes) {
        command(ParseError{"too_long", "a command line longer than " + std::to_string(limits.max_input_bytes) +
                                           " bytes (commands.max_line_bytes); its rest is discarded", 0});
        skipping_line_ = true;
        line_.clear();
        continue;
      }
      line_ += data[i];
      continue;
    }
    if (!skipping_line_) {
      if (!line_.empty() && line_.back() == '\r') line_.pop_back();
      if (line_.find_first_not_of(" \t") != std::string::npos) command(parse_text_command(line_, limits));
    }
    skipping_line_ = false;
    line_.clear();
  }
}

void Session::on_proto(const char* data, std::size_t n) {
  decoder_.feed(std::string_view(data, n));
  for (;;) {
    v1::ClientCommand c;
    const auto status = decoder_.next(c);
    if (status == delimited::Decoder::Status::kNeedMore) return;
    if (status == delimited::Decoder::Status::kMessage) {
      command(from_proto(c));
      continue;
    }
    command(decoder_.error());
    if (decoder_.failed()) {  // the stream cannot resynchronise
      spdlog::info("net client_closed id={} peer={} reason={}", id(), figures_.peer, decoder_.error().code);
      finish_after_flush();
      return;
    }
  }
}

void Session::command(const Result<Command>& parsed) {
  std::string reply;
  if (!parsed) {
    ++figures_.bad_commands;
    server_.count_bad_command();
    reply = error_reply(figures_.wire, parsed.error());
  } else {
    const Command& c = parsed.value();
    if (const auto* s = std::get_if<SubscribeCommand>(&c); s && !s->udp) {
      subscription_ = *s;
      subscribed_ = true;
      rate_.reset();
    } else if (std::holds_alternative<UnsubscribeCommand>(c)) {
      subscribed_ = false;
    }
    reply = server_.handle(id(), figures_.wire, c);
  }
  queue(std::make_shared<const std::string>(std::move(reply)), false);
}

std::optional<std::pair<View, Wire>> Session::wants() const {
  if (!subscribed_ || closing_ || closed_) return std::nullopt;
  return std::pair{subscription_.view, figures_.wire};
}

void Session::offer(const FrameEncodings& frame) {
  if (!subscribed_ || closing_ || closed_) return;
  if (!rate_.pass(frame.frame().t_capture_us(), subscription_.max_rate_hz)) return;
  if (server_.config().naive_fanout) {
    queue(std::make_shared<const std::string>(encode_frame(frame.frame(), subscription_.view, figures_.wire)), true);
    return;
  }
  queue(frame.made(subscription_.view, figures_.wire), true);
}

void Session::queue(Buffer bytes, bool frame) {
  if (closed_) return;
  if (frame && !server_.config().naive_fanout && queued_frames_ >= server_.config().queue_frames) {
    for (auto it = queue_.begin(); it != queue_.end(); ++it) {  // the oldest queued frame
      if (it->frame) {
        queue_.erase(it);
        --queued_frames_;
        ++figures_.frames_dropped;
        server_.count_drop();
        break;
      }
    }
  }
  queue_.push_back({std::move(bytes), frame});
  if (frame) ++queued_frames_;
  write();
}

void Session::write() {
  if (writing_ || closed_ || queue_.empty()) return;
  in_flight_.assign(std::make_move_iterator(queue_.begin()), std::make_move_iterator(queue_.end()));
  queue_.clear();
  queued_frames_ = 0;
  std::vector<asio::const_buffer> buffers;
  buffers.reserve(in_flight_.size());
  for (const auto& i : in_flight_) buffers.emplace_back(asio::buffer(*i.bytes));
  // Most writes fit the socket's buffer at once: sent now, no asynchronous
  // operation to complete later (a third of the fan-out's cost per client).
  boost::system::error_code ec;
  const std::size_t total = asio::buffer_size(buffers);
  const std::size_t now = socket_.write_some(buffers, ec);
  if (ec && ec != asio::error::would_block && ec != asio::error::try_again) {
    close("write_error");
    return;
  }
  if (now == total) {
    written(total);
    return;
  }
  // The rest when the socket can take it.
  std::size_t skip = now;
  while (skip >= buffers.front().size()) {
    skip -= buffers.front().size();
    buffers.erase(buffers.begin());
  }
  buffers.front() += skip;
  writing_ = true;
  write_started_us_ = monotonic_now_us();
  asio::async_write(socket_, buffers, [self = shared_from_this(), now](boost::system::error_code e, std::size_t n) {
    self->writing_ = false;
    if (self->closed_) return;
    if (e) {
      self->close("write_error");
      return;
    }
    self->written(now + n);
  });
}

void Session::written(std::size_t bytes) {
  figures_.bytes_sent += bytes;
  for (const auto& i : in_flight_) figures_.frames_sent += i.frame ? 1 : 0;
  in_flight_.clear();
  if (read_paused_ && !closing_) {
    read_paused_ = false;
    read();
  }
  if (queue_.empty() && closing_) {
    close("closed_after_error");
    return;
  }
  write();
}

void Session::finish_after_flush() {
  closing_ = true;
  if (!writing_ && queue_.empty()) close("closed_after_error");
}

void Session::close(std::string_view reason) {
  if (closed_) return;
  closed_ = true;
  boost::system::error_code ec;
  socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ec);
  socket_.close(ec);
  queue_.clear();
  // Told on the server's thread: a close can come from a fan-out share.
  asio::post(socket_.get_executor(), [&server = server_, id = id(), why = std::string(reason)] {
    server.session_closed(id, why);
  });
}

}  // namespace percept::net
