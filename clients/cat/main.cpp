// percept-cat: prints perceptd's frames (see clients/README.md).

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>

#include "cat/cat_options.hpp"
#include "cat/frame_stats.hpp"
#include "logging/logging.hpp"

using namespace percept;
using namespace std::chrono_literals;

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

cat::Sources start_sources(const cat::CatOptions& o, cat::FrameQueue& queue) {
  cat::Sources sources;
  for (std::size_t i = 0; i < o.hosts.size(); ++i) {
    if (o.udp_port) {
      const auto port = static_cast<std::uint16_t>(*o.udp_port == 0 ? 0 : *o.udp_port + i);
      cat::start_udp(sources, o.hosts[i], port, o.source, queue, g_stop);
    } else {
      cat::start_tcp(sources, o.hosts[i], o.source, queue, g_stop);
    }
  }
  if (o.multicast) cat::start_multicast(sources, *o.multicast, o.interface_address, queue, g_stop);
  return sources;
}

// Prints frames until the count, the duration, a signal, or every source ending.
cat::FrameStats print_frames(const cat::CatOptions& o, cat::FrameQueue& queue, const cat::Sources& sources) {
  cat::FrameStats stats;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.duration_s);
  if (const auto h = cat::header(o.format); !h.empty()) std::printf("%s\n", h.c_str());
  while (!g_stop && !cat::all_done(sources)) {
    if (o.duration_s > 0 && std::chrono::steady_clock::now() >= end) break;
    auto r = queue.pop(50ms);
    if (!r) continue;
    stats.add(r->frame, r->t_receipt_us);
    std::printf("%s\n", cat::format_frame(r->frame, o.format, r->t_receipt_us).c_str());
    std::fflush(stdout);
    if (o.count > 0 && stats.frames() >= o.count) break;
  }
  return stats;
}

}  // namespace

int main(int argc, char** argv) {
  cat::CatOptions options;
  if (auto code = cat::parse_cat_options(argc, argv, options)) return *code;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGPIPE, SIG_IGN);  // stdout closed (| head): printing fails, we stop below
  try {
    setup_logging("percept-cat", options.log_level);
    cat::FrameQueue queue;
    cat::Sources sources = start_sources(options, queue);
    const auto stats = print_frames(options, queue, sources);
    g_stop = true;
    bool failed = false;
    for (auto& s : sources) {
      s->thread.join();
      failed = failed || s->failed;
    }
    for (const auto& line : stats.summary()) std::fprintf(stderr, "percept-cat: %s\n", line.c_str());
    for (const auto& line : cat::source_summary(sources)) std::fprintf(stderr, "percept-cat: %s\n", line.c_str());
    if (queue.dropped() > 0) std::fprintf(stderr, "percept-cat: dropped_by_printing=%llu\n",
                                          static_cast<unsigned long long>(queue.dropped()));
    return failed ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "percept-cat: " << e.what() << "\n";
    return 1;
  }
}
