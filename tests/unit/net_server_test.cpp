// net::Server in-process on loopback: a client that never reads has its
// queue bounded (the oldest frames dropped and counted) and is cut off
// after the stall timeout; one over net.max_clients is refused with an error.
#include "net/server.hpp"

#include <atomic>

#include <future>
#include <thread>

#include <gtest/gtest.h>

#include "support/net_probe.hpp"
#include "support/random_frame.hpp"

namespace percept::net {
namespace {

using namespace std::chrono_literals;

class Running {
 public:
  explicit Running(NetConfig c) {
    c.bind_address = "127.0.0.1";
    c.proto_port = c.text_port = c.udp_port = 0;
    server_ = std::make_unique<Server>(io_, c, 3, nullptr);
    server_->start();
    thread_ = std::thread([this] { io_.run(); });
  }
  ~Running() {
    boost::asio::post(io_, [this] { server_->stop(); });
    guard_.reset();
    thread_.join();
  }
  Server& server() { return *server_; }
  std::vector<SessionFigures> sessions() {
    std::promise<std::vector<SessionFigures>> p;
    boost::asio::post(io_, [&] { p.set_value(server_->sessions()); });
    return p.get_future().get();
  }
  void wait_clients(std::uint64_t n) {
    for (int i = 0; i < 500 && server_->figures().clients != n; ++i) std::this_thread::sleep_for(5ms);
  }

 private:
  boost::asio::io_context io_;
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> guard_ = boost::asio::make_work_guard(io_);
  std::unique_ptr<Server> server_;
  std::thread thread_;
};

TEST(NetServer, AStalledClientsQueueStaysBoundedAndItIsCutOff) {
  NetConfig c;
  c.queue_frames = 8;
  c.send_buffer_bytes = 4096;
  c.stall_timeout_s = 0.5;
  Running r(c);
  testing::TcpProbe stalled("127.0.0.1", r.server().text_port(), 4096);
  r.wait_clients(1);
  for (std::uint64_t n = 1; n <= 400; ++n) {
    v1::Frame f = testing::random_frame(n);  // about 2 kB of text with its free-space grid
    f.set_frame_number(n);
    r.server().publish(std::move(f));
  }
  std::this_thread::sleep_for(100ms);
  const auto s = r.sessions();
  ASSERT_EQ(s.size(), 1u);
  EXPECT_GT(s[0].frames_dropped, 300u);
  EXPECT_LE(400 - s[0].frames_dropped - s[0].frames_sent, 8u + 1u) << "queued: at most queue_frames and the one in flight";
  EXPECT_EQ(r.server().figures().drops, s[0].frames_dropped);
  r.wait_clients(0);
  EXPECT_EQ(r.server().figures().clients, 0u);
  EXPECT_EQ(r.server().figures().stalled, 1u);
  EXPECT_TRUE(stalled.wait_closed(2s));
}

TEST(NetServer, OneClientOverTheMaximumIsRefusedWithAnError) {
  NetConfig c;
  c.max_clients = 2;
  Running r(c);
  testing::TcpProbe a("127.0.0.1", r.server().text_port()), b("127.0.0.1", r.server().text_port());
  r.wait_clients(2);
  testing::TcpProbe third("127.0.0.1", r.server().text_port());
  const auto l = third.line(2s);
  ASSERT_TRUE(l);
  EXPECT_EQ(l->rfind("(error too_many_clients", 0), 0u) << *l;
  EXPECT_TRUE(third.wait_closed(2s));
  EXPECT_EQ(r.server().figures().refused, 1u);
  EXPECT_EQ(a.line(2s)->rfind("(hello", 0), 0u) << "the others are served";
}

TEST(FanoutPool, EachIndexOnceOverEveryShareAndRunAfterRun) {
  FanoutPool pool(3);
  EXPECT_EQ(pool.threads(), 3u);
  for (const std::size_t n : {0u, 1u, 5u, 6u, 1000u}) {
    std::vector<std::atomic<int>> hits(n);
    pool.run(n, [&](std::size_t i) { ++hits[i]; });
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(hits[i].load(), 1) << "n=" << n << " i=" << i;
  }
}

// Many clients, so the frames go out over the pool's threads: every client
// gets every frame, in order.
TEST(NetServer, ManyClientsOverSeveralThreadsGetEveryFrameInOrder) {
  NetConfig c;
  c.fanout_threads = 2;
  Running r(c);
  std::vector<std::unique_ptr<testing::TcpProbe>> clients;
  for (int i = 0; i < 24; ++i) clients.push_back(std::make_unique<testing::TcpProbe>("127.0.0.1", r.server().proto_port()));
  r.wait_clients(24);
  for (std::uint64_t n = 1; n <= 30; ++n) {
    v1::Frame f = testing::random_frame(n);
    f.set_frame_number(n);
    r.server().publish(std::move(f));
  }
  for (auto& cl : clients) {
    ASSERT_TRUE(cl->message(2s)->has_hello());
    for (std::uint64_t n = 1; n <= 30; ++n) {
      const auto m = cl->message(2s);
      ASSERT_TRUE(m && m->has_frame());
      EXPECT_EQ(m->frame().frame_number(), n);
    }
  }
  EXPECT_EQ(r.server().figures().drops, 0u);
}

}  // namespace
}  // namespace percept::net
