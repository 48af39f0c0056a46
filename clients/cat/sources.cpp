#include "cat/sources.hpp"

#include <spdlog/spdlog.h>

#include "client/udp_receiver.hpp"

namespace percept::cat {

using namespace std::chrono_literals;

namespace {

// Errors that mean "not there yet" rather than "refused".
bool transient(const ParseError& e) {
  return e.code == "timeout" || e.code == "disconnected" || e.code == "connect_failed";
}

// Connects and subscribes, retrying while perceptd is away; false when stopped or refused.
bool subscribe_tcp(Source& src, client::Client& c, const v1::Subscribe& sub, const std::atomic<bool>& stop,
                   bool retry) {
  std::string last_reason;
  while (!stop) {
    auto hello = c.connect(200ms);
    auto ack = hello ? c.subscribe(sub) : Result<v1::Ack>(hello.error());
    if (!ack && retry && transient(ack.error()) && ack.error().message != last_reason) {
      last_reason = ack.error().message;  // said once until the reason changes
      spdlog::warn("waiting source=\"{}\" reason=\"{}\"", src.name, last_reason);
    }
    if (ack) {
      spdlog::info("connected source=\"{}\" robot_id={} version={}", src.name, c.hello().robot_id(), c.hello().version());
      return true;
    }
    if (!transient(ack.error()) || !retry) {
      spdlog::error("refused source=\"{}\" code={} message=\"{}\"", src.name, ack.error().code, ack.error().message);
      src.failed = true;
      return false;
    }
  }
  return false;
}

void run_tcp(Source& src, client::ClientOptions options, v1::Subscribe sub, FrameQueue& queue,
             const std::atomic<bool>& stop) {
  client::Client c(options);
  if (subscribe_tcp(src, c, sub, stop, options.reconnect)) {
    bool up = true;
    while (!stop) {
      if (auto frame = c.next_frame(100ms)) {
        queue.push({std::move(*frame), c.last_receipt_us()});
        ++src.frames;
      }
      if (up != c.connected()) {
        up = c.connected();
        if (up) spdlog::warn("reconnected source=\"{}\" reconnects={}", src.name, c.stats().reconnects);
        else spdlog::warn("disconnected source=\"{}\" reason=\"{}\"", src.name, c.last_error() ? c.last_error()->message : "");
      }
      if (!up && !options.reconnect) break;
    }
  }
  src.reconnects = c.stats().reconnects;
  src.bad_messages = c.stats().bad_messages;
  src.done = true;
}

void receive_udp(Source& src, client::UdpReceiver& rx, FrameQueue& queue, const std::atomic<bool>& stop) {
  while (!stop) {
    if (auto frame = rx.next_frame(100ms)) {
      queue.push({std::move(*frame), rx.last_receipt_us()});
      ++src.frames;
    }
  }
  src.bad_messages = rx.stats().bad_datagrams;
}

void run_udp(Source& src, client::Endpoint server, std::uint16_t port, SourceSettings s, FrameQueue& queue,
             const std::atomic<bool>& stop) {
  auto rx = client::UdpReceiver::open_unicast(port);
  if (!rx) {
    spdlog::error("udp source=\"{}\" {}", src.name, rx.error().message);
    src.failed = true;
  }
  while (rx && !stop) {
    auto ack = rx.value().subscribe(server, s.subscription, s.client.wire, 1s, s.client.udp_lease_s);
    if (ack) {
      spdlog::info("subscribed source=\"{}\" local_port={}", src.name, rx.value().local_port());
      receive_udp(src, rx.value(), queue, stop);
    } else if (!transient(ack.error())) {
      spdlog::error("refused source=\"{}\" code={} message=\"{}\"", src.name, ack.error().code, ack.error().message);
      src.failed = true;
      break;
    }
  }
  src.done = true;
}

void run_multicast(Source& src, client::Endpoint group, std::string interface_address, FrameQueue& queue,
                   const std::atomic<bool>& stop) {
  auto rx = client::UdpReceiver::open_multicast(group.host, group.port, interface_address);
  if (rx) {
    receive_udp(src, rx.value(), queue, stop);
  } else {
    spdlog::error("multicast source=\"{}\" {}", src.name, rx.error().message);
    src.failed = true;
  }
  src.done = true;
}

Source& add(Sources& out, std::string name) {
  out.push_back(std::make_unique<Source>());
  out.back()->name = std::move(name);
  return *out.back();
}

}  // namespace

void start_tcp(Sources& out, const client::Endpoint& server, const SourceSettings& s, FrameQueue& queue,
               const std::atomic<bool>& stop) {
  Source& src = add(out, "tcp " + client::to_string(server));
  client::ClientOptions options = s.client;
  options.server = server;
  src.thread = std::thread(run_tcp, std::ref(src), options, s.subscription, std::ref(queue), std::cref(stop));
}

void start_udp(Sources& out, const client::Endpoint& server, std::uint16_t port, const SourceSettings& s,
               FrameQueue& queue, const std::atomic<bool>& stop) {
  Source& src = add(out, "udp " + client::to_string(server));
  SourceSettings udp = s;
  if (udp.subscription.format() == v1::FORMAT_UNSPECIFIED) {  // datagrams in the command's form
    udp.subscription.set_format(s.client.wire == client::Wire::kProto ? v1::PROTOBUF : v1::SEXP);
  }
  src.thread = std::thread(run_udp, std::ref(src), server, port, udp, std::ref(queue), std::cref(stop));
}

void start_multicast(Sources& out, const client::Endpoint& group, const std::string& interface_address,
                     FrameQueue& queue, const std::atomic<bool>& stop) {
  Source& src = add(out, "multicast " + client::to_string(group));
  src.thread = std::thread(run_multicast, std::ref(src), group, interface_address, std::ref(queue), std::cref(stop));
}

void register_client_settings(settings::Registry& r, client::ClientOptions& c) {
  r.add("client.reconnect", &c.reconnect, "reconnect when perceptd goes away");
  r.add("client.backoff_min_s", &c.backoff_min_s, "first wait between reconnection attempts, doubling each time");
  r.add("client.backoff_max_s", &c.backoff_max_s, "longest wait between reconnection attempts");
  r.add("client.connect_timeout_s", &c.connect_timeout_s, "one connection attempt: resolve, connect, hello");
  r.add("client.reply_timeout_s", &c.reply_timeout_s, "wait for a command's reply");
  r.add("client.udp_lease_s", &c.udp_lease_s, "perceptd's net.udp_lease_s; a UDP subscription is renewed at a third");
}

std::vector<std::string> source_summary(const Sources& sources) {
  std::vector<std::string> lines;
  for (const auto& s : sources) {
    lines.push_back("source=\"" + s->name + "\" frames=" + std::to_string(s->frames) +
                    " reconnects=" + std::to_string(s->reconnects) + " bad_messages=" + std::to_string(s->bad_messages) +
                    (s->failed ? " failed" : ""));
  }
  return lines;
}

bool all_done(const Sources& sources) {
  for (const auto& s : sources) {
    if (!s->done) return false;
  }
  return true;
}

}  // namespace percept::cat
