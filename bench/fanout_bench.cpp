// Fan-out of perceptd's network server on loopback: N TCP clients reading
// Protobuf frames of 5 objects at 60 Hz, optionally beside clients that never
// read. Prints, for the shared-buffer fan-out and, in the same run, a naive
// baseline (a copy of each frame per client, unbounded queues): server CPU
// per frame, latency from t_sent_us to receipt (p50/p99), frames lost by the
// clients that read, and how much the process grew.
//   fanout_bench [--clients 1,10,100,1000] [--stalled 100] [--seconds 5] [--hz 60] [--threads 2] [--json FILE]
#include <pthread.h>
#include <sys/epoll.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "delimited/delimited.hpp"
#include "net/server.hpp"
#include "support/net_probe.hpp"
#include "support/random_frame.hpp"
#include "time/monotonic.hpp"

using namespace percept;

namespace {

struct Setup {
  int clients = 0, stalled = 0;
  unsigned threads = 2;  // net.fanout_threads
  bool naive = false;
  double seconds = 5, hz = 60;
};

struct Figures {
  Setup setup;
  std::uint64_t published = 0, received = 0, lost = 0, server_drops = 0;
  double cpu_us_per_frame = 0, p50_ms = 0, p99_ms = 0, max_ms = 0, growth_mb = 0;
};

double rss_mb() {
  long pages = 0, resident = 0;
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f && std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
  if (f) std::fclose(f);
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

double clock_us(clockid_t id) {
  timespec ts{};
  if (clock_gettime(id, &ts) != 0) return 0;
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) / 1e3;
}

double thread_cpu_us(pthread_t t) {
  clockid_t id;
  return pthread_getcpuclockid(t, &id) == 0 ? clock_us(id) : 0;
}

// The server's CPU: the whole process's less the readers' and the
// publisher's (this thread's), so the fan-out's helper threads count.
double server_cpu_us(pthread_t reader) {
  return clock_us(CLOCK_PROCESS_CPUTIME_ID) - thread_cpu_us(reader) - clock_us(CLOCK_THREAD_CPUTIME_ID);
}

// The readers: every connection on one epoll, each with its own decoder.
struct Readers {
  std::vector<std::unique_ptr<testing::TcpProbe>> conns;
  std::vector<delimited::Decoder> decoders;
  std::vector<double> latencies_ms;
  std::uint64_t received = 0;

  void read_until(const std::atomic<bool>& stop) {
    const int ep = epoll_create1(0);
    for (std::size_t i = 0; i < conns.size(); ++i) {
      epoll_event ev{EPOLLIN, {.u64 = i}};
      epoll_ctl(ep, EPOLL_CTL_ADD, conns[i]->fd(), &ev);
    }
    std::vector<epoll_event> events(256);
    std::vector<char> buf(1 << 16);
    while (!stop) {
      const int n = epoll_wait(ep, events.data(), static_cast<int>(events.size()), 20);
      const Micros now = monotonic_now_us();
      for (int e = 0; e < n; ++e) {
        const std::size_t i = events[static_cast<std::size_t>(e)].data.u64;
        const ssize_t got = ::recv(conns[i]->fd(), buf.data(), buf.size(), MSG_DONTWAIT);
        if (got <= 0) continue;
        decoders[i].feed(std::string_view(buf.data(), static_cast<std::size_t>(got)));
        v1::ServerMessage m;
        while (decoders[i].next(m) == delimited::Decoder::Status::kMessage) {
          if (!m.has_frame()) continue;
          ++received;
          latencies_ms.push_back(static_cast<double>(now - m.frame().t_sent_us()) / 1000.0);
        }
      }
    }
    ::close(ep);
  }
};

Figures run(const Setup& s) {
  boost::asio::io_context io;
  net::NetConfig c;
  c.bind_address = "127.0.0.1";
  c.proto_port = c.text_port = c.udp_port = 0;
  c.naive_fanout = s.naive;
  c.fanout_threads = s.threads;
  c.max_clients = 4096;
  c.stall_timeout_s = 3600;  // the stalled ones stay for the whole run
  net::Server server(io, c, 1, nullptr);
  server.start();
  auto guard = boost::asio::make_work_guard(io);
  std::thread server_thread([&] { io.run(); });

  Readers r;
  for (int i = 0; i < s.clients; ++i) r.conns.push_back(std::make_unique<testing::TcpProbe>("127.0.0.1", server.proto_port()));
  r.decoders.resize(r.conns.size());
  std::vector<std::unique_ptr<testing::TcpProbe>> stalled;
  for (int i = 0; i < s.stalled; ++i) {
    stalled.push_back(std::make_unique<testing::TcpProbe>("127.0.0.1", server.proto_port(), 4096));
  }
  while (server.figures().clients < static_cast<std::uint64_t>(s.clients + s.stalled)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::atomic<bool> stop{false};
  std::thread reader([&] { r.read_until(stop); });

  const double rss0 = rss_mb(), cpu0 = server_cpu_us(reader.native_handle());
  const auto frames = static_cast<std::uint64_t>(s.seconds * s.hz);
  const Micros t0 = monotonic_now_us();
  for (std::uint64_t n = 1; n <= frames; ++n) {
    std::this_thread::sleep_until(std::chrono::steady_clock::time_point(
        std::chrono::microseconds(t0 + static_cast<Micros>(static_cast<double>(n) * 1e6 / s.hz))));
    testing::RandomFrameOptions o;
    o.free_space = false;
    v1::Frame f = testing::random_frame(n, o);
    f.set_frame_number(n);
    f.set_t_capture_us(monotonic_now_us());
    server.publish(std::move(f));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  Figures out;
  out.setup = s;
  out.cpu_us_per_frame = (server_cpu_us(reader.native_handle()) - cpu0) / static_cast<double>(frames);
  out.growth_mb = rss_mb() - rss0;
  stop = true;
  reader.join();
  out.published = frames;
  out.server_drops = server.figures().drops;
  boost::asio::post(io, [&] { server.stop(); });
  guard.reset();
  server_thread.join();

  out.received = r.received;
  const std::uint64_t expected = static_cast<std::uint64_t>(s.clients) * frames;
  out.lost = expected - std::min(r.received, expected);  // gaps and frames never arrived
  auto& l = r.latencies_ms;
  std::sort(l.begin(), l.end());
  if (!l.empty()) {
    out.p50_ms = l[l.size() / 2];
    out.p99_ms = l[std::min(l.size() - 1, l.size() * 99 / 100)];
    out.max_ms = l.back();
  }
  return out;
}

std::vector<int> parse_list(const char* s) {
  std::vector<int> out;
  for (const char* p = s; *p;) {
    out.push_back(std::atoi(p));
    while (*p && *p != ',') ++p;
    if (*p) ++p;
  }
  return out;
}

void print(const Figures& f) {
  std::printf("%-6s %7d %7d %9.1f %8.3f %8.3f %8.3f %8llu %8llu %9.1f\n", f.setup.naive ? "naive" : "shared",
              f.setup.clients, f.setup.stalled, f.cpu_us_per_frame, f.p50_ms, f.p99_ms, f.max_ms,
              static_cast<unsigned long long>(f.lost), static_cast<unsigned long long>(f.server_drops), f.growth_mb);
  std::fflush(stdout);
}

std::string json_of(const Figures& f) {
  char b[512];
  std::snprintf(b, sizeof b,
                "{\"fanout\":\"%s\",\"threads\":%u,\"clients\":%d,\"stalled\":%d,\"hz\":%.0f,\"frames\":%llu,\"server_cpu_us_per_frame\":%.2f,"
                "\"p50_ms\":%.4f,\"p99_ms\":%.4f,\"max_ms\":%.4f,\"lost_by_readers\":%llu,\"server_drops\":%llu,\"growth_mb\":%.2f}",
                f.setup.naive ? "naive" : "shared", f.setup.threads, f.setup.clients, f.setup.stalled, f.setup.hz,
                static_cast<unsigned long long>(f.published), f.cpu_us_per_frame, f.p50_ms, f.p99_ms, f.max_ms,
                static_cast<unsigned long long>(f.lost), static_cast<unsigned long long>(f.server_drops), f.growth_mb);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> clients{1, 10, 100, 1000};
  int stalled = 100;
  Setup base;
  std::string json;
  for (int i = 1; i < argc; ++i) {
    const auto arg = [&] { return i + 1 < argc ? argv[++i] : ""; };
    if (!std::strcmp(argv[i], "--clients")) clients = parse_list(arg());
    else if (!std::strcmp(argv[i], "--stalled")) stalled = std::atoi(arg());
    else if (!std::strcmp(argv[i], "--seconds")) base.seconds = std::atof(arg());
    else if (!std::strcmp(argv[i], "--hz")) base.hz = std::atof(arg());
    else if (!std::strcmp(argv[i], "--threads")) base.threads = static_cast<unsigned>(std::atoi(arg()));
    else if (!std::strcmp(argv[i], "--json")) json = arg();
    else {
      std::printf("usage: fanout_bench [--clients 1,10,100,1000] [--stalled 100] [--seconds 5] [--hz 60] [--threads 2] [--json FILE]\n"
                  "  each client count with the shared fan-out and the naive baseline, then the largest\n"
                  "  count beside --stalled clients that never read (0: skip)\n");
      return std::strcmp(argv[i], "--help") == 0 ? 0 : 2;
    }
  }
  rlimit fds{};
  getrlimit(RLIMIT_NOFILE, &fds);
  fds.rlim_cur = fds.rlim_max;
  setrlimit(RLIMIT_NOFILE, &fds);

  std::printf("fanout clients stalled cpu_us/fr   p50_ms   p99_ms   max_ms     lost    drops grow_MB\n");
  std::vector<Figures> all;
  for (const int n : clients) {
    for (const bool naive : {false, true}) {
      Setup s = base;
      s.clients = n;
      s.naive = naive;
      all.push_back(run(s));
      print(all.back());
    }
    const Figures& shared = all[all.size() - 2];
    const Figures& naive = all.back();
    std::printf("  ratio naive/shared at %d clients: cpu %.2f, p99 %.2f\n", n,
                naive.cpu_us_per_frame / std::max(shared.cpu_us_per_frame, 1e-9), naive.p99_ms / std::max(shared.p99_ms, 1e-9));
  }
  if (stalled > 0 && !clients.empty()) {
    for (const bool naive : {false, true}) {
      Setup s = base;
      s.clients = *std::max_element(clients.begin(), clients.end());
      s.stalled = stalled;
      s.naive = naive;
      all.push_back(run(s));
      print(all.back());
    }
  }
  if (!json.empty()) {
    std::ofstream out(json);
    out << "[\n";
    for (std::size_t i = 0; i < all.size(); ++i) out << "  " << json_of(all[i]) << (i + 1 < all.size() ? ",\n" : "\n");
    out << "]\n";
  }
  return 0;
}
