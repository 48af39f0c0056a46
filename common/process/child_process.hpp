#pragma once
// ChildProcess: runs a program with its stdin and stdout on pipes, collects
// its output lines on a thread, and lets the caller wait for a line (perceptd
// runs the simulated firmware this way; so do the tests).

#include <sys/types.h>

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace percept::process {

class ChildProcess {
 public:
  // Keeps at most `max_lines` of its output (the oldest go first); 0: all.
  explicit ChildProcess(const std::vector<std::string>& argv, std::size_t max_lines = 0);
  ~ChildProcess();  // closes stdin, waits 2 s, then kills
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  void send_line(const std::string& line);
  // Waits for a line (any seen so far, from index `from` on) matching `pred`.
  // Indices count every line the child printed, dropped ones included.
  std::optional<std::string> wait_for(const std::function<bool(const std::string&)>& pred,
                                      std::chrono::milliseconds timeout, std::size_t from = 0);
  std::vector<std::string> lines() const;
  std::size_t line_count() const;
  bool running();
  // Closes its stdin and waits (up to 2 s, then kills it): its exit status,
  // or -1 if it had to be killed or died of a signal.
  int finish();
  pid_t pid() const { return pid_; }

 private:
  void read_loop();

  pid_t pid_ = -1;
  int in_ = -1, out_ = -1;
  std::thread reader_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<std::string> lines_;
  std::size_t max_lines_ = 0;
  std::size_t dropped_ = 0;  // lines dropped from the front
  bool eof_ = false;
  bool reaped_ = false;
  int exit_status_ = -1;
};

}  // namespace percept::process
