#pragma once
// Session: one TCP client, in either wire format. It reads commands (text
// lines or length-prefixed ClientCommands, both bounded), hands each to the
// server and queues the one reply; it queues frames its subscription wants,
// dropping the oldest frame when its queue is full, with one write in flight
// (every queued buffer gathered into it). Replies are never dropped.

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <utility>  // Boost 1.74 Asio uses std::exchange without including it
#include <boost/asio.hpp>

#include "delimited/delimited.hpp"
#include "net/commands.hpp"
#include "net/frame_encoding.hpp"
#include "net/rate_gate.hpp"
#include "time/monotonic.hpp"

namespace percept::net {

class Server;

struct SessionFigures {
  std::uint64_t id = 0;
  std::string peer;
  Wire wire = Wire::kText;
  std::uint64_t frames_sent = 0, frames_dropped = 0, bytes_sent = 0, bad_commands = 0;
};

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(Server& server, boost::asio::ip::tcp::socket socket, Wire wire, std::uint64_t id);

  void start();  // the hello, then reading
  // The view and wire this session's frames are encoded in; nullopt while
  // it wants none.
  std::optional<std::pair<View, Wire>> wants() const;
  // Queues the frame if the subscription wants it now; `frame` must hold
  // the encoding wants() names (FrameEncodings::get). Sessions may be
  // offered a frame from several threads at once, each session from one.
  void offer(const FrameEncodings& frame);
  void close(std::string_view reason);
  // True when a write has made no progress since `since_us`.
  bool stalled_since(Micros since_us) const { return writing_ && write_started_us_ < since_us; }
  const SessionFigures& figures() const { return figures_; }
  std::uint64_t id() const { return figures_.id; }

 private:
  struct Item {
    Buffer bytes;
    bool frame = false;  // frames may be dropped, replies never
  };
  void read();
  void on_text(const char* data, std::size_t n);
  void on_proto(const char* data, std::size_t n);
  void command(const Result<Command>& parsed);
  void queue(Buffer bytes, bool frame);
  void write();
  void written(std::size_t bytes);  // the in-flight batch is out
  void finish_after_flush();

  Server& server_;
  boost::asio::ip::tcp::socket socket_;
  SessionFigures figures_;
  std::array<char, 4096> read_buf_{};
  std::string line_;
  bool skipping_line_ = false;  // a line over the limit: its rest is discarded
  delimited::Decoder decoder_;

  std::deque<Item> queue_;
  std::size_t queued_frames_ = 0;
  std::vector<Item> in_flight_;
  bool writing_ = false;
  Micros write_started_us_ = 0;
  bool closing_ = false, closed_ = false;
  bool read_paused_ = false;
  static constexpr std::size_t kMaxPendingReplies = 64;

  bool subscribed_ = true;
  SubscribeCommand subscription_;
  RateGate rate_;
};

}  // namespace percept::net
