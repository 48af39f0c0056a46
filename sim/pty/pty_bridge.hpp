#pragma once
// PtyBridge: the firmware's serial port as a pseudo-terminal. The host opens
// the slave side (its path, or a symlink to it that stays the same across
// reconnects); we hold the master. Our own bridge rather than simavr's
// uart_pty, which stalls when the host sends more than ~512 bytes while the
// firmware is silent.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

namespace percept::sim {

class PtyBridge {
 public:
  // `link_path`: a symlink to create to the slave (empty: none).
  explicit PtyBridge(std::string link_path) : link_path_(std::move(link_path)) {}
  ~PtyBridge();
  PtyBridge(const PtyBridge&) = delete;
  PtyBridge& operator=(const PtyBridge&) = delete;

  // Creates a new pty (raw mode); throws std::runtime_error on failure.
  void open();
  // Hangs up: the host's side sees the port vanish. Pending output is lost.
  void close();
  bool is_open() const { return master_ >= 0; }
  const std::string& slave_path() const { return slave_path_; }
  // The path the host should open: the link if there is one.
  const std::string& host_path() const { return link_path_.empty() ? slave_path_ : link_path_; }

  // Bytes the host wrote (nonblocking; 0 when none).
  std::size_t read(std::uint8_t* buf, std::size_t cap);
  // Queues bytes for the host; the oldest are dropped past `kMaxQueued`.
  void write(const std::uint8_t* data, std::size_t n);
  // Writes as much of the queue as the pty takes now.
  void flush();
  std::uint64_t dropped_bytes() const { return dropped_; }

  static constexpr std::size_t kMaxQueued = 64 * 1024;

 private:
  std::string link_path_;
  std::string slave_path_;
  int master_ = -1;
  int slave_keepalive_ = -1;  // keeps the pty usable while the host is away
  std::deque<std::uint8_t> out_;
  std::uint64_t dropped_ = 0;
};

}  // namespace percept::sim
