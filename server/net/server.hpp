#pragma once
// Server: perceptd's network side (docs/network.md). TCP listeners for both
// wire formats, UDP unicast subscriptions and multicast (udp_fanout), the
// head lease, and the fan-out of each published frame: encoded once per
// distinct view into shared buffers, queued to each session. Everything runs
// on one io_context thread; publish() may be called from any thread.

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <utility>  // Boost 1.74 Asio uses std::exchange without including it
#include <boost/asio.hpp>

#include "net/commands.hpp"
#include "net/fanout_pool.hpp"
#include "net/head_lease.hpp"
#include "net/net_config.hpp"
#include "net/session.hpp"
#include "net/udp_fanout.hpp"

namespace percept::net {

inline constexpr std::string_view kErrNoLink = "no_link";
inline constexpr std::string_view kErrNoFreeSpace = "no_free_space";
inline constexpr std::string_view kErrTooManyClients = "too_many_clients";

struct ServerFigures {
  std::uint64_t clients = 0, connections = 0, refused = 0, stalled = 0;
  std::uint64_t frames = 0, encodings = 0, drops = 0, bad_commands = 0, head_commands = 0;
  UdpFigures udp;
};

class Server {
 public:
  // Moves the head; returns an error code (kErrNoLink) or empty on success.
  using HeadHandler = std::function<std::string_view(double pan_deg, double tilt_deg)>;

  // Starts a floor capture; returns an error code or empty on success.
  using FloorHandler = std::function<std::string_view()>;

  Server(boost::asio::io_context& io, NetConfig config, std::uint32_t robot_id, HeadHandler head);
  // Before start(): what (capture_floor) does; without one it is refused.
  void set_floor_capture(FloorHandler handler) { floor_ = std::move(handler); }
  ~Server();
  // Binds every listener; throws std::runtime_error naming the address.
  void start();
  void stop();
  // Any thread: the frame goes out to every subscriber, t_sent_us stamped.
  void publish(v1::Frame frame);

  ServerFigures figures() const;
  std::vector<SessionFigures> sessions() const;  // on the io thread only
  std::uint16_t proto_port() const { return proto_port_; }
  std::uint16_t text_port() const { return text_port_; }
  std::uint16_t udp_port() const;

  // For sessions and the UDP side.
  const NetConfig& config() const { return config_; }
  std::uint32_t robot_id() const { return robot_id_; }
  std::string handle(std::uint64_t client, Wire wire, const Command& command,
                     const boost::asio::ip::udp::endpoint* sender = nullptr);
  void session_closed(std::uint64_t id, std::string_view reason);
  void count_drop() { ++drops_; }
  void count_bad_command() { ++bad_commands_; }

 private:
  struct Listener {
    std::unique_ptr<boost::asio::ip::tcp::acceptor> acceptor;
    Wire wire;
  };
  std::uint16_t listen(std::uint32_t port, Wire wire);
  void accept(Listener& l);
  void fan_out(std::shared_ptr<const v1::Frame> frame);
  void sweep();

  boost::asio::io_context& io_;
  NetConfig config_;
  std::uint32_t robot_id_;
  HeadHandler head_;
  HeadLease lease_;
  std::vector<std::unique_ptr<Listener>> listeners_;
  std::map<std::uint64_t, std::shared_ptr<Session>> sessions_;
  std::unique_ptr<UdpFanout> udp_;
  FanoutPool pool_;
  boost::asio::steady_timer sweep_timer_;
  std::uint64_t next_id_ = 1;
  std::uint16_t proto_port_ = 0, text_port_ = 0;
  bool stopped_ = false;

  std::atomic<std::uint64_t> clients_{0}, connections_{0}, refused_{0}, stalled_{0};
  FloorHandler floor_;
  std::atomic<std::uint64_t> frames_{0}, encodings_{0}, drops_{0}, bad_commands_{0}, head_commands_{0};
};

}  // namespace percept::net
