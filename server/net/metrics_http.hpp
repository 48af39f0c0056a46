#pragma once
// MetricsHttp: a small HTTP/1.1 server (Boost.Beast) that answers GET
// /metrics with the Prometheus text the callback renders, 404 elsewhere.
// One request per connection; requests bounded in size and time.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <utility>  // Boost 1.74 Asio uses std::exchange without including it
#include <boost/asio.hpp>

namespace percept::net {

class MetricsHttp {
 public:
  using Render = std::function<std::string()>;
  MetricsHttp(boost::asio::io_context& io, Render render);
  // Throws std::runtime_error naming the address.
  void start(const boost::asio::ip::address& bind, std::uint16_t port);
  void stop();
  std::uint16_t port() const { return port_; }
  std::uint64_t requests() const { return requests_; }

 private:
  void accept();
  Render render_;
  boost::asio::ip::tcp::acceptor acceptor_;
  std::uint16_t port_ = 0;
  std::uint64_t requests_ = 0;
};

}  // namespace percept::net
