// perceptd's network side, end to end: perceptd --sim as a process (the
// firmware in simavr, the simulated camera, the detector), clients of both
// wire formats on loopback. One perceptd serves every test of the suite.
#include <sched.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <string_view>
#include <thread>

#include <gtest/gtest.h>

#include "client/client.hpp"
#include "frame_text/frame_text.hpp"
#include "support/net_probe.hpp"
#include "process/child_process.hpp"

namespace percept {
namespace {

using namespace std::chrono_literals;
using testing::TcpProbe;
using testing::UdpProbe;

// Under a sanitizer the renderer and the detector run 10 (ASan) to 100
// (TSan) times slower: perceptd renders small plain images and skips the
// detector so that frames still come at 30 a second through every thread, and
// the checks on detected objects are left to the normal build.
constexpr bool kLight = !std::string_view(PERCEPT_SANITIZE).empty();
constexpr const char* kLightSettings =
    " --set capture.width_px=160 --set capture.height_px=120 --set vision.enabled=false"
    " --set sim.render.noise=false --set sim.render.vignetting=false --set sim.render.motion_blur=false";
// A busy machine's sanitized perceptd loses more camera slots: counts that
// follow from the frame rate are then asked to be non-trivial only (what
// each test checks stays the same).
int frames_at_least(int normal, int sanitized) { return kLight ? sanitized : normal; }

struct Ports {
  std::uint16_t proto = 0, text = 0, udp = 0, metrics = 0;
};

// perceptd on free ports; its log (stderr) comes through the child's stdout.
// The port number after `key` in one of perceptd's log lines (not std::regex:
// GCC 12 warns in its headers under the sanitizers, and CI builds with -Werror).
std::uint16_t port_after(const std::string& line, const std::string& key) {
  const std::size_t at = line.find(key);
  if (at == std::string::npos) throw std::runtime_error("no " + key + " in: " + line);
  return static_cast<std::uint16_t>(std::stoi(line.substr(at + key.size())));
}

class Perceptd {
 public:
  explicit Perceptd(const std::vector<std::string>& extra = {}) {
    std::string cmd = std::string("exec '") + PERCEPTD + "' --sim --set vision.models_dir='" + MODELS +
                      "' --set net.bind_address=127.0.0.1 --set net.proto_port=0 --set net.text_port=0"
                      " --set net.udp_port=0 --set log.status_interval_s=0.5 --set net.head_lease_s=1.5"
                      " --set net.metrics_enabled=true --set net.metrics_port=0";
    if (kLight) cmd += kLightSettings;
    for (const auto& e : extra) cmd += " " + e;
    process_ = std::make_unique<process::ChildProcess>(std::vector<std::string>{"/bin/sh", "-c", cmd + " 2>&1"});
    const auto listening = process_->wait_for([](const std::string& l) { return l.find(" listening ") != std::string::npos; }, 60s);
    if (!listening) throw std::runtime_error("perceptd did not start listening");
    ports_ = {port_after(*listening, "proto_port="), port_after(*listening, "text_port="),
              port_after(*listening, "udp_port=")};
    const auto metrics = process_->wait_for([](const std::string& l) { return l.find(" metrics_port=") != std::string::npos; }, 60s);
    if (!metrics) throw std::runtime_error("no metrics port");
    ports_.metrics = port_after(*metrics, "metrics_port=");
    if (!process_->wait_for([](const std::string& l) { return l.find(" ready ") != std::string::npos; }, 60s)) {
      throw std::runtime_error("perceptd not ready");
    }
  }
  // Resident memory of perceptd, MB.
  double rss_mb() const {
    std::ifstream status("/proc/" + std::to_string(process_->pid()) + "/status");
    std::string key;
    double kb = 0;
    while (status >> key) {
      if (key == "VmRSS:") {
        status >> kb;
        break;
      }
    }
    return kb / 1024.0;
  }
  const Ports& ports() const { return ports_; }
  process::ChildProcess& process() { return *process_; }
  // The value of `key=` in the newest status line.
  std::string status(const std::string& key) {
    const auto lines = process_->lines();
    for (auto it = lines.rbegin(); it != lines.rend(); ++it) {
      if (it->find(" status ") == std::string::npos) continue;
      const auto at = it->find(" " + key + "=");
      if (at == std::string::npos) return "";
      const auto from = at + key.size() + 2;
      return it->substr(from, it->find(' ', from) - from);
    }
    return "";
  }

 private:
  std::unique_ptr<process::ChildProcess> process_;
  Ports ports_;
};

class PerceptdNet : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new Perceptd(); }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  static Perceptd* server_;
};
Perceptd* PerceptdNet::server_ = nullptr;

std::optional<v1::Frame> next_text_frame(TcpProbe& c, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    const auto l = c.line(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()));
    if (!l) return std::nullopt;
    if (l->rfind("(frame ", 0) != 0) continue;
    auto f = frame_text::read(*l);
    if (f.ok()) return f.value();
  }
  return std::nullopt;
}

std::optional<v1::Frame> next_proto_frame(TcpProbe& c, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    const auto m = c.message(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()));
    if (!m) return std::nullopt;
    if (m->has_frame()) return m->frame();
  }
  return std::nullopt;
}

std::string http_get(std::uint16_t port, const std::string& path) {
  TcpProbe c("127.0.0.1", port);
  c.send("GET " + path + " HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n");
  std::string all;
  while (auto l = c.line(3s)) all += *l + "\n";
  return all;
}

// The frames perceptd dropped for the client on local port `port`, from its
// metrics; nullopt when it has no such client.
std::optional<long> client_drops(std::uint16_t metrics_port, std::uint16_t port) {
  const std::string m = http_get(metrics_port, "/metrics");
  const std::string peer = "peer=\"127.0.0.1:" + std::to_string(port) + "\"} ";
  for (std::size_t at = m.find("percept_client_drops_total{"); at != std::string::npos;
       at = m.find("percept_client_drops_total{", at + 1)) {
    const std::size_t end = m.find('\n', at);
    const std::string line = m.substr(at, end == std::string::npos ? std::string::npos : end - at);
    const std::size_t p = line.find(peer);
    if (p != std::string::npos) return std::stol(line.substr(p + peer.size()));
  }
  return std::nullopt;
}

// Text with no command: a hello, then frames.
TEST_F(PerceptdNet, ATextClientGetsFramesWithNoCommand) {
  TcpProbe c("127.0.0.1", server_->ports().text);
  const auto hello = c.line(5s);
  ASSERT_TRUE(hello);
  EXPECT_EQ(hello->rfind("(hello (service perceptd)", 0), 0u) << *hello;
  for (int i = 0; i < 5; ++i) {
    const auto f = next_text_frame(c, 5s);
    ASSERT_TRUE(f) << "frame " << i;
    EXPECT_GT(f->t_capture_us(), 0);
    EXPECT_GE(f->t_sent_us(), f->t_capture_us());
    EXPECT_EQ(f->ir_size(), 5);
  }
}

// The same frames over Protobuf/TCP, text/TCP and Protobuf/UDP.
TEST_F(PerceptdNet, BothFormatsAndBothTransportsCarryTheSameFrames) {
  TcpProbe proto("127.0.0.1", server_->ports().proto);
  TcpProbe text("127.0.0.1", server_->ports().text);
  UdpProbe udp;
  text.send("(subscribe (format proto) (udp 127.0.0.1 " + std::to_string(udp.port()) + "))\n");
  ASSERT_TRUE(proto.message(5s)->has_hello());
  std::map<std::uint64_t, v1::Frame> by_proto, by_text, by_udp;
  const auto until = std::chrono::steady_clock::now() + 3s;
  while (std::chrono::steady_clock::now() < until) {
    if (auto f = next_proto_frame(proto, 1s)) by_proto[f->frame_number()] = *f;
    if (auto f = next_text_frame(text, 1s)) by_text[f->frame_number()] = *f;
    while (auto d = udp.receive(0ms)) {
      v1::ServerMessage m;
      ASSERT_TRUE(m.ParseFromString(*d));
      if (m.has_frame()) by_udp[m.frame().frame_number()] = m.frame();
    }
  }
  int compared = 0, with_objects = 0;
  for (const auto& [n, p] : by_proto) {
    if (!by_text.count(n) || !by_udp.count(n)) continue;
    ++compared;
    const v1::Frame& t = by_text[n];
    const v1::Frame& u = by_udp[n];
    EXPECT_EQ(p.SerializeAsString(), u.SerializeAsString()) << "frame " << n;
    EXPECT_EQ(p.t_capture_us(), t.t_capture_us());
    EXPECT_EQ(p.t_sent_us(), t.t_sent_us());
    EXPECT_NEAR(p.head().pan_deg(), t.head().pan_deg(), 0.006);
    ASSERT_EQ(p.objects_size(), t.objects_size()) << "frame " << n;
    with_objects += p.objects_size() > 0;
    for (int i = 0; i < p.objects_size(); ++i) {
      EXPECT_EQ(p.objects(i).kind(), t.objects(i).kind());
      EXPECT_NEAR(p.objects(i).bearing_deg(), t.objects(i).bearing_deg(), 0.006);
      EXPECT_NEAR(p.objects(i).range_cm(), t.objects(i).range_cm(), 0.006);
      EXPECT_EQ(p.objects(i).box().width_px(), t.objects(i).box().width_px());
    }
  }
  EXPECT_GE(compared, frames_at_least(20, 2));
  if (!kLight) {
    EXPECT_GE(with_objects, frames_at_least(5, 1));
  }
}

TEST_F(PerceptdNet, AKindsFilterAndARateAreObeyed) {
  TcpProbe c("127.0.0.1", server_->ports().text);
  c.send("(subscribe (kinds obstacle teammate) (rate 5))\n");
  std::vector<v1::Frame> frames;
  const auto until = std::chrono::steady_clock::now() + 3s;
  bool acked = false;
  while (std::chrono::steady_clock::now() < until) {
    const auto l = c.line(1s);
    if (!l) continue;
    if (*l == "(ok subscribe)") acked = true;
    if (acked && l->rfind("(frame ", 0) == 0) frames.push_back(frame_text::read(*l).value());
  }
  ASSERT_TRUE(acked);
  EXPECT_GE(frames.size(), static_cast<std::size_t>(frames_at_least(11, 2)));  // 5 Hz for 3 s, less the first frame's wait
  EXPECT_LE(frames.size(), 17u);
  int objects = 0;
  for (const auto& f : frames) {
    for (const auto& o : f.objects()) {
      ++objects;
      EXPECT_TRUE(o.kind() == v1::OBSTACLE || o.kind() == v1::TEAMMATE) << o.kind();
    }
  }
  if (!kLight) {
    EXPECT_GT(objects, 0);
  }
}

TEST_F(PerceptdNet, PingsAreAnsweredWithTheServerClock) {
  TcpProbe c("127.0.0.1", server_->ports().proto);
  v1::ClientCommand ping;
  ping.mutable_ping()->set_nonce(42);
  ping.mutable_ping()->set_t_client_us(1234);
  ASSERT_TRUE(c.send(testing::delimited_command(ping)));
  const auto before = std::chrono::steady_clock::now().time_since_epoch();
  for (int i = 0; i < 200; ++i) {
    const auto m = c.message(5s);
    ASSERT_TRUE(m);
    if (!m->has_pong()) continue;
    EXPECT_EQ(m->pong().nonce(), 42u);
    EXPECT_EQ(m->pong().t_client_us(), 1234);
    // Same host, same monotonic clock.
    EXPECT_NEAR(static_cast<double>(m->pong().t_server_us()),
                static_cast<double>(std::chrono::duration_cast<std::chrono::microseconds>(before).count()), 2e6);
    return;
  }
  FAIL() << "no pong";
}

// Bad input on every port gets an error (or, where a stream cannot go on, a
// logged disconnect), and a well-behaved client beside it loses nothing.
TEST_F(PerceptdNet, GarbageOnEveryPortHarmsNoOne) {
  TcpProbe watcher("127.0.0.1", server_->ports().proto);
  ASSERT_TRUE(next_proto_frame(watcher, 5s));

  TcpProbe text("127.0.0.1", server_->ports().text);
  std::mt19937 rng(7);
  std::string noise(4096, '\0');
  for (auto& ch : noise) ch = static_cast<char>(rng() % 256 == '\n' ? 'x' : rng() % 256);
  text.send(noise + "\n");
  text.send(std::string(1 << 20, 'a') + "\n");
  text.send(std::string(100, '(') + "\n");
  text.send("(ping 9)\n");
  std::vector<std::string> replies;
  while (auto l = text.line(3s)) {
    if (l->rfind("(frame", 0) == 0 || l->rfind("(hello", 0) == 0) continue;
    replies.push_back(*l);
    if (l->rfind("(pong 9 ", 0) == 0) break;
  }
  ASSERT_GE(replies.size(), 3u);
  EXPECT_EQ(replies.back().rfind("(pong 9 ", 0), 0u) << "the connection went on";
  bool too_long = false, too_deep = false;
  for (const auto& r : replies) {
    too_long |= r.rfind("(error too_long", 0) == 0;
    too_deep |= r.rfind("(error too_deep", 0) == 0;
  }
  EXPECT_TRUE(too_long);
  EXPECT_TRUE(too_deep);

  // A half-sent command held open, then an oversized varint: closed.
  TcpProbe half("127.0.0.1", server_->ports().text);
  half.send("(subscribe (kinds ball");
  TcpProbe proto("127.0.0.1", server_->ports().proto);
  proto.send(std::string("\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\x01", 11));
  bool got_error = false;
  while (auto m = proto.message(3s)) got_error |= m->has_error();
  EXPECT_TRUE(got_error);
  EXPECT_TRUE(proto.wait_closed(3s));

  UdpProbe udp;
  udp.send_to("127.0.0.1", server_->ports().udp, noise.substr(0, 512));
  const auto reply = udp.receive(3s);
  ASSERT_TRUE(reply);
  v1::ServerMessage m;
  ASSERT_TRUE(m.ParseFromString(*reply));
  EXPECT_TRUE(m.has_error());

  // The watcher kept getting frames, and perceptd dropped none of them.
  int frames = 0;
  const auto until = std::chrono::steady_clock::now() + 1s;
  while (std::chrono::steady_clock::now() < until) {
    ASSERT_TRUE(next_proto_frame(watcher, 2s));
    ++frames;
  }
  EXPECT_GE(frames, frames_at_least(10, 1));
  EXPECT_EQ(client_drops(server_->ports().metrics, watcher.local_port()), 0L);
  EXPECT_TRUE(half.send(")\n")) << "the half-sent command's connection is still up";
}

// One controller at a time; its head command moves the simulated head
// through the firmware in simavr.
TEST_F(PerceptdNet, AHeadCommandMovesTheHeadAndASecondControllerIsRefused) {
  TcpProbe a("127.0.0.1", server_->ports().text);
  TcpProbe b("127.0.0.1", server_->ports().text);
  a.send("(head 25 30)\n");
  b.send("(head -25 30)\n");
  std::optional<std::string> ok, refused;
  while (auto l = a.line(3s)) {
    if (l->rfind("(ok head)", 0) == 0 || l->rfind("(error", 0) == 0) { ok = *l; break; }
  }
  while (auto l = b.line(3s)) {
    if (l->rfind("(ok head)", 0) == 0 || l->rfind("(error", 0) == 0) { refused = *l; break; }
  }
  ASSERT_TRUE(ok && refused);
  EXPECT_EQ(*ok, "(ok head)");
  EXPECT_EQ(refused->rfind("(error not_controller", 0), 0u) << *refused;
  // Frames soon show the head at 25 degrees pan.
  bool reached = false;
  for (int i = 0; i < 60 && !reached; ++i) {
    a.send("(head 25 30)\n");  // keep the lease
    const auto f = next_text_frame(a, 2s);
    ASSERT_TRUE(f);
    reached = std::abs(f->head().pan_deg() - 25.0f) < 1.0f && std::abs(f->head().tilt_deg() - 30.0f) < 1.0f;
  }
  EXPECT_TRUE(reached);
}

// A client that never reads does not delay the others; its drops are counted
// and it is cut off after net.stall_timeout_s.
// A reader's latencies from t_sent_us over `span`, sorted (ms).
std::vector<double> read_for(TcpProbe& reader, std::chrono::milliseconds span) {
  std::vector<double> ms;
  const auto until = std::chrono::steady_clock::now() + span;
  while (std::chrono::steady_clock::now() < until) {
    const auto f = next_proto_frame(reader, 2s);
    if (!f) break;
    const auto now = std::chrono::duration_cast<std::chrono::microseconds>(
                         std::chrono::steady_clock::now().time_since_epoch()).count();
    ms.push_back(static_cast<double>(now - f->t_sent_us()) / 1000.0);
  }
  std::sort(ms.begin(), ms.end());
  return ms;
}

TEST(PerceptdNetSlowClient, AClientThatNeverReadsDelaysNoOne) {
  Perceptd server({"--set net.stall_timeout_s=2", "--set net.queue_frames=4", "--set net.send_buffer_bytes=4096"});
  TcpProbe reader("127.0.0.1", server.ports().proto);
  const std::vector<double> alone = read_for(reader, 2s);
  const double rss_before = server.rss_mb();
  std::vector<std::unique_ptr<TcpProbe>> stalled;
  for (int i = 0; i < 5; ++i) stalled.push_back(std::make_unique<TcpProbe>("127.0.0.1", server.ports().text, 4096));
  const std::vector<double> beside = read_for(reader, 4s);
  ASSERT_GE(alone.size(), static_cast<std::size_t>(frames_at_least(30, 3)));
  ASSERT_GE(beside.size(), static_cast<std::size_t>(frames_at_least(60, 5)));  // the camera's own rate is not the point
  // The median latency stays what it was alone, within a millisecond's noise.
  EXPECT_LT(beside[beside.size() / 2], alone[alone.size() / 2] + (kLight ? 5.0 : 1.0));
  EXPECT_LT(beside.back(), kLight ? 1000.0 : 100.0);
  EXPECT_EQ(client_drops(server.ports().metrics, reader.local_port()), 0L) << "the reader lost frames to the stalled";
  // The stalled ones were cut off, and said so in the log.
  EXPECT_TRUE(server.process().wait_for([](const std::string& l) { return l.find("client_stalled") != std::string::npos; }, 5s));
  EXPECT_NE(server.status("net_drops"), "0");
  // A loose bound: perceptd alone grows 5-20 MB in its first seconds (glibc arenas, OpenCV).
  // fanout_bench measures what stalled clients cost (100 beside 1000 readers).
  EXPECT_LT(server.rss_mb() - rss_before, 64.0) << "perceptd grew while its clients stalled";
}

TEST_F(PerceptdNet, MetricsAreServedOverHttp) {
  TcpProbe client("127.0.0.1", server_->ports().text);
  ASSERT_TRUE(next_text_frame(client, 5s));
  const std::string m = http_get(server_->ports().metrics, "/metrics");
  EXPECT_EQ(m.rfind("HTTP/1.1 200 OK", 0), 0u) << m.substr(0, 200);
  EXPECT_NE(m.find("# TYPE percept_camera_frames_total counter"), std::string::npos);
  EXPECT_NE(m.find("percept_net_clients{robot=\"0\"} 1"), std::string::npos) << m;
  EXPECT_NE(m.find("percept_stage_seconds_total{robot=\"0\",stage=\"detect\"}"), std::string::npos);
  EXPECT_NE(m.find("percept_client_drops_total{robot=\"0\",client="), std::string::npos);
  EXPECT_NE(m.find("percept_link_up{robot=\"0\"} 1"), std::string::npos);
  EXPECT_EQ(http_get(server_->ports().metrics, "/other").rfind("HTTP/1.1 404", 0), 0u);
}

// A port free now (for a perceptd that must come back on the same one).
std::uint16_t free_port() {
  UdpProbe u;  // UDP and TCP ports are separate, but a free UDP one is almost always free for TCP too
  return u.port();
}

// perceptd goes away and comes back on the same port: the client library
// reconnects by itself, sends its subscription again, and frames flow.
TEST(PerceptdRestart, TheClientLibraryReconnects) {
  const std::uint16_t port = free_port();
  const std::string at = "--set net.proto_port=" + std::to_string(port);
  auto server = std::make_unique<Perceptd>(std::vector<std::string>{at});
  client::ClientOptions o;
  o.server = {"127.0.0.1", port};
  o.backoff_max_s = 0.5;
  client::Client c(o);
  ASSERT_TRUE(c.connect(5s).ok());
  v1::Subscribe ball_only;
  ball_only.set_format(v1::PROTOBUF);
  ball_only.add_kinds(v1::BALL);
  ASSERT_TRUE(c.subscribe(ball_only).ok());
  ASSERT_TRUE(c.next_frame(5s));
  server.reset();  // perceptd stops (killed when it does not go in 2 s)
  while (c.next_frame(300ms)) {  // what it sent before it went
  }
  EXPECT_FALSE(c.connected());
  server = std::make_unique<Perceptd>(std::vector<std::string>{at});
  std::optional<v1::Frame> f;
  for (int i = 0; i < 20 && !f; ++i) f = c.next_frame(1s);
  ASSERT_TRUE(f) << "no frame after perceptd came back";
  EXPECT_GE(c.stats().reconnects, 1u);
  for (int i = 0; i < 30; ++i) {  // the subscription came back with it
    const auto g = c.next_frame(2s);
    ASSERT_TRUE(g);
    for (const auto& obj : g->objects()) EXPECT_EQ(obj.kind(), v1::BALL);
  }
}

// UDP unicast: a subscription by datagram delivers, and lapses unless renewed.
TEST(PerceptdUdp, ASubscriptionByDatagramDeliversAndLapses) {
  Perceptd server({"--set net.udp_lease_s=1.5"});
  UdpProbe c;
  c.send_to("127.0.0.1", server.ports().udp, "(subscribe (kinds ball))");
  const auto ack = c.receive(3s);
  ASSERT_TRUE(ack);
  EXPECT_EQ(*ack, "(ok subscribe)\n");
  int frames = 0;
  const auto until = std::chrono::steady_clock::now() + 1s;
  while (std::chrono::steady_clock::now() < until) {
    const auto d = c.receive(3s);
    ASSERT_TRUE(d);
    ASSERT_EQ(d->rfind("(frame ", 0), 0u) << *d;
    const auto f = frame_text::read(std::string_view(*d).substr(0, d->size() - 1));
    ASSERT_TRUE(f.ok());
    for (const auto& o : f.value().objects()) EXPECT_EQ(o.kind(), v1::BALL);
    ++frames;
  }
  EXPECT_GE(frames, frames_at_least(20, 2));
  // Not renewed: within the lease and a little, nothing more comes.
  std::this_thread::sleep_for(1s);
  while (c.receive(0ms)) {
  }
  EXPECT_FALSE(c.receive(500ms));
  EXPECT_TRUE(server.process().wait_for([](const std::string& l) { return l.find("udp_lapsed") != std::string::npos; }, 1s));
}

// Multicast inside a network namespace of this test's own (only lo, which
// is up and multicast-capable there): no datagram can leave the machine.
TEST(PerceptdMulticast, EveryFrameGoesToTheGroup) {
  if (::unshare(CLONE_NEWNET) != 0) GTEST_SKIP() << "needs root for a network namespace (unshare -n)";
  ASSERT_EQ(std::system("ip link set lo up && ip link set lo multicast on"), 0);
  UdpProbe group("0.0.0.0", 0);
  group.join("239.255.80.67");
  Perceptd server({"--set net.multicast.enabled=true", "--set net.multicast.interface=127.0.0.1",
                   "--set net.multicast.port=" + std::to_string(group.port())});
  std::uint64_t last = 0;
  int frames = 0;
  const auto until = std::chrono::steady_clock::now() + 2s;
  while (std::chrono::steady_clock::now() < until) {
    const auto d = group.receive(2s);
    ASSERT_TRUE(d) << "no multicast datagram";
    v1::ServerMessage m;
    ASSERT_TRUE(m.ParseFromString(*d));
    ASSERT_TRUE(m.has_frame());
    EXPECT_GT(m.frame().frame_number(), last);
    last = m.frame().frame_number();
    ++frames;
  }
  EXPECT_GE(frames, frames_at_least(30, 3));
}

}  // namespace
}  // namespace percept
