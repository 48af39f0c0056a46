#pragma once
// percept-cat's sources, one thread each: a TCP connection to each host, a
// UDP receiver subscribed to each host's UDP command port, or a multicast
// group. Each puts its frames on the queue until stopped.

#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "cat/frame_queue.hpp"
#include "client/client.hpp"
#include "client/endpoint.hpp"
#include "settings/registry.hpp"

namespace percept::cat {

struct SourceSettings {
  client::ClientOptions client;  // server and wire set per host
  v1::Subscribe subscription;
};

// A running source; its counters are read when it has stopped.
struct Source {
  std::string name;  // e.g. "tcp localhost:5510"
  std::atomic<std::uint64_t> frames{0}, reconnects{0}, bad_messages{0};
  std::atomic<bool> failed{false};  // could not start, or perceptd refused the subscription
  std::atomic<bool> done{false};    // the thread has ended (stopped, failed, or down without reconnect)
  std::thread thread;
};

using Sources = std::vector<std::unique_ptr<Source>>;

void start_tcp(Sources& out, const client::Endpoint& server, const SourceSettings& s, FrameQueue& queue,
               const std::atomic<bool>& stop);
// Frames to local port `port` (0: any), subscribed by datagram to `server`'s UDP command port.
void start_udp(Sources& out, const client::Endpoint& server, std::uint16_t port, const SourceSettings& s,
               FrameQueue& queue, const std::atomic<bool>& stop);
void start_multicast(Sources& out, const client::Endpoint& group, const std::string& interface_address,
                     FrameQueue& queue, const std::atomic<bool>& stop);

// The client.* settings (clients/README.md) into `c`.
void register_client_settings(settings::Registry& r, client::ClientOptions& c);

// Counters of every source, one line each.
std::vector<std::string> source_summary(const Sources& sources);
// True when every source has ended.
bool all_done(const Sources& sources);

}  // namespace percept::cat
