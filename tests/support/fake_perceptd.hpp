#pragma once
// FakePerceptd: a small stand-in for perceptd's network side
// (docs/network.md) for the client tests. It listens on 127.0.0.1 on free
// ports (Protobuf, text and UDP commands), says hello, answers subscribe,
// unsubscribe, head and ping, records every command it read (text commands
// as the ClientCommand they mean), and sends the frames a test publishes to
// each client in the format it subscribed to, over TCP or UDP. It runs on
// its own thread; every method may be called from the test's thread.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "percept.pb.h"

namespace percept::testing {

struct FakePerceptdOptions {
  std::uint32_t robot_id = 3;
  std::int64_t clock_offset_us = 0;  // added to our monotonic clock in pongs
  std::string head_token;            // head commands must carry it when set
};

// What the fake has seen, for tests to wait on.
struct FakePerceptdLog {
  std::vector<v1::ClientCommand> commands;  // in the order read, from every client
  std::size_t accepted = 0;                 // TCP connections accepted
  std::size_t open_sessions = 0;
};

class FakePerceptd {
 public:
  explicit FakePerceptd(FakePerceptdOptions options = {});
  ~FakePerceptd();
  FakePerceptd(const FakePerceptd&) = delete;
  FakePerceptd& operator=(const FakePerceptd&) = delete;

  std::uint16_t proto_port() const;
  std::uint16_t text_port() const;
  std::uint16_t udp_port() const;

  // Sends the frame to every subscribed client (TCP and UDP); returns once queued.
  void publish(const v1::Frame& frame);
  // Sends `line` as it is (plus "\n") to every text client.
  void send_text_line(const std::string& line);
  // Closes every connection and stops listening; reopen() listens again on the same ports.
  void close_all();
  void reopen();

  // Waits until `done(log)` holds; false after `timeout`.
  bool wait_for(const std::function<bool(const FakePerceptdLog&)>& done, std::chrono::milliseconds timeout);
  FakePerceptdLog log() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace percept::testing
