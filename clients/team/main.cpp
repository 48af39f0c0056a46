// percept-team: one view of a team of robots from their perceptd (see
// clients/README.md).

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <map>

#include "logging/logging.hpp"
#include "team/team_options.hpp"

using namespace percept;
using namespace std::chrono_literals;

namespace {

using Clock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

cat::Sources start_sources(const team::TeamOptions& o, cat::FrameQueue& queue) {
  cat::Sources sources;
  for (const auto& host : o.hosts) cat::start_tcp(sources, host, o.source, queue, g_stop);
  if (o.multicast) cat::start_multicast(sources, *o.multicast, o.interface_address, queue, g_stop);
  return sources;
}

// Keeps each robot's latest frame and prints a view every interval until
// the count, the duration, a signal, or every source ending.
void show_views(const team::TeamOptions& o, cat::FrameQueue& queue, const cat::Sources& sources) {
  std::map<std::uint32_t, v1::Frame> latest;
  const auto interval = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.interval_s));
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.duration_s));
  auto next_view = Clock::now() + interval;
  std::uint64_t views = 0;
  while (!g_stop && !cat::all_done(sources)) {
    const auto now = Clock::now();
    if (o.duration_s > 0 && now >= end) break;
    if (now >= next_view) {
      const auto view = team::make_view(latest, monotonic_now_us(), o.view);
      std::printf("%s\n", team::format_view(view, ++views, o.format).c_str());
      std::fflush(stdout);
      if (o.count > 0 && views >= o.count) break;
      next_view += interval;
      continue;
    }
    const auto wait = std::min<Clock::duration>(50ms, next_view - now);
    if (auto r = queue.pop(std::chrono::duration_cast<std::chrono::milliseconds>(wait) + 1ms)) {
      latest[r->frame.robot_id()] = std::move(r->frame);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  team::TeamOptions options;
  if (auto code = team::parse_team_options(argc, argv, options)) return *code;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGPIPE, SIG_IGN);  // stdout closed (| head): printing fails, we stop on the signal or count
  try {
    setup_logging("percept-team", options.log_level);
    cat::FrameQueue queue;
    cat::Sources sources = start_sources(options, queue);
    show_views(options, queue, sources);
    g_stop = true;
    bool failed = false;
    for (auto& s : sources) {
      s->thread.join();
      failed = failed || s->failed;
    }
    for (const auto& line : cat::source_summary(sources)) std::fprintf(stderr, "percept-team: %s\n", line.c_str());
    return failed ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "percept-team: " << e.what() << "\n";
    return 1;
  }
}
