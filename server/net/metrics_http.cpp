#include "net/metrics_http.hpp"

#include <chrono>
#include <stdexcept>

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <fmt/format.h>

namespace percept::net {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using asio::ip::tcp;

namespace {

// One connection: read a request (8 KiB at most, 5 s), answer, close.
class Exchange : public std::enable_shared_from_this<Exchange> {
 public:
  Exchange(tcp::socket socket, const MetricsHttp::Render& render) : stream_(std::move(socket)), render_(render) {
    parser_.header_limit(8192);
    parser_.body_limit(0);
  }
  void start() {
    stream_.expires_after(std::chrono::seconds(5));
    http::async_read(stream_, buffer_, parser_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (!ec) self->answer();
    });
  }

 private:
  void answer() {
    const auto& req = parser_.get();
    auto res = std::make_shared<http::response<http::string_body>>();
    res->version(req.version());
    res->set(http::field::server, "perceptd");
    if (req.method() == http::verb::get && req.target() == "/metrics") {
      res->result(http::status::ok);
      res->set(http::field::content_type, "text/plain; version=0.0.4");
      res->body() = render_();
    } else {
      res->result(http::status::not_found);
      res->set(http::field::content_type, "text/plain");
      res->body() = "perceptd serves /metrics only\n";
    }
    res->keep_alive(false);
    res->prepare_payload();
    http::async_write(stream_, *res, [self = shared_from_this(), res](beast::error_code, std::size_t) {
      beast::error_code ignored;
      self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    });
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_{8192};
  http::request_parser<http::empty_body> parser_;
  MetricsHttp::Render render_;
};

}  // namespace

MetricsHttp::MetricsHttp(asio::io_context& io, Render render) : render_(std::move(render)), acceptor_(io) {}

void MetricsHttp::start(const asio::ip::address& bind, std::uint16_t port) {
  const tcp::endpoint at(bind, port);
  try {
    acceptor_.open(at.protocol());
    acceptor_.set_option(tcp::acceptor::reuse_address(true));
    if (bind.is_v6()) acceptor_.set_option(asio::ip::v6_only(false));
    acceptor_.bind(at);
    acceptor_.listen();
  } catch (const boost::system::system_error& e) {
    throw std::runtime_error(fmt::format("cannot listen on TCP {}:{} (net.metrics_port): {}", bind.to_string(), port,
                                         e.code().message()));
  }
  port_ = acceptor_.local_endpoint().port();
  accept();
}

void MetricsHttp::stop() {
  boost::system::error_code ec;
  acceptor_.close(ec);
}

void MetricsHttp::accept() {
  acceptor_.async_accept([this](boost::system::error_code ec, tcp::socket socket) {
    if (ec == asio::error::operation_aborted || !acceptor_.is_open()) return;
    if (!ec) {
      ++requests_;
      std::make_shared<Exchange>(std::move(socket), render_)->start();
    }
    accept();
  });
}

}  // namespace percept::net
