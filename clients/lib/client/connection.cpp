#include "client/connection.hpp"

namespace percept::client::detail {

using boost::system::error_code;
using tcp = asio::ip::tcp;

Connection::Connection(asio::io_context& io, Wire wire, std::size_t max_message_bytes)
    : io_(io), wire_(wire), max_message_bytes_(max_message_bytes), socket_(io),
      decoder_(wire, max_message_bytes), buffer_(64 * 1024) {}

std::optional<ParseError> Connection::open(const Endpoint& endpoint, Clock::time_point deadline) {
  close();
  tcp::resolver resolver(io_);
  error_code ec;
  tcp::resolver::results_type addresses;
  const bool resolved = run_until(
      io_, deadline,
      [&](bool& done) {
        resolver.async_resolve(endpoint.host, std::to_string(endpoint.port),
                               [&](const error_code& e, tcp::resolver::results_type r) {
                                 ec = e;
                                 addresses = std::move(r);
                                 done = true;
                               });
      },
      [&] { resolver.cancel(); });
  if (!resolved) return ParseError{"timeout", "resolving " + to_string(endpoint) + " took too long", 0};
  if (ec) return ParseError{"connect_failed", "cannot resolve " + to_string(endpoint) + ": " + ec.message(), 0};
  const bool connected = run_until(
      io_, deadline,
      [&](bool& done) {
        asio::async_connect(socket_, addresses, [&](const error_code& e, const tcp::endpoint&) {
          ec = e;
          done = true;
        });
      },
      [&] { socket_.close(); });
  if (!connected) {
    close();
    return ParseError{"timeout", "connecting to " + to_string(endpoint) + " took too long", 0};
  }
  if (ec) {
    close();
    return ParseError{"connect_failed", "cannot connect to " + to_string(endpoint) + ": " + ec.message(), 0};
  }
  close_on_exec(socket_.native_handle());
  socket_.set_option(tcp::no_delay(true), ec);
  return std::nullopt;
}

void Connection::close() {
  error_code ignored;
  if (socket_.is_open()) socket_.close(ignored);
  decoder_ = MessageDecoder(wire_, max_message_bytes_);  // a new connection starts a new stream
}

std::optional<ParseError> Connection::send(std::string_view bytes, Clock::time_point deadline) {
  if (!is_open()) return ParseError{"disconnected", "not connected", 0};
  error_code ec;
  const bool sent = run_until(
      io_, deadline,
      [&](bool& done) {
        asio::async_write(socket_, asio::buffer(bytes.data(), bytes.size()), [&](const error_code& e, std::size_t) {
          ec = e;
          done = true;
        });
      },
      [&] {
        error_code ignored;
        socket_.cancel(ignored);
      });
  if (sent && !ec) return std::nullopt;
  close();  // a partly written command leaves the stream unusable
  return ParseError{sent ? "disconnected" : "timeout", sent ? "sending failed: " + ec.message() : "sending took too long", 0};
}

Incoming Connection::closed(std::string code, std::string message) {
  close();
  Incoming in;
  in.kind = Incoming::Kind::kClosed;
  in.error = ParseError{std::move(code), std::move(message), 0};
  return in;
}

Incoming Connection::receive(Clock::time_point deadline) {
  while (true) {
    if (auto next = decoder_.next()) {
      Incoming in;
      if (next->ok()) {
        in.kind = Incoming::Kind::kMessage;
        in.message = std::move(*next).value();
        last_receipt_us_ = last_read_us_;
      } else if (decoder_.failed()) {
        return closed(next->error().code, next->error().message);
      } else {
        in.kind = Incoming::Kind::kBadMessage;
        in.error = next->error();
      }
      return in;
    }
    if (!is_open()) return closed("disconnected", "not connected");
    error_code ec;
    std::size_t n = 0;
    run_until(
        io_, deadline,
        [&](bool& done) {
          socket_.async_read_some(asio::buffer(buffer_), [&](const error_code& e, std::size_t k) {
            ec = e;
            n = k;
            done = true;
          });
        },
        [&] {
          error_code ignored;
          socket_.cancel(ignored);
        });
    if (n > 0) {
      last_read_us_ = monotonic_now_us();
      bytes_received_ += n;
      decoder_.feed(std::string_view(buffer_.data(), n));
      continue;
    }
    if (ec == asio::error::operation_aborted) return Incoming{};  // the deadline passed
    if (ec) return closed("disconnected", ec == asio::error::eof ? "perceptd closed the connection" : ec.message());
  }
}

}  // namespace percept::client::detail
