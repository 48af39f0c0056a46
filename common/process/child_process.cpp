#include "process/child_process.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace percept::process {

ChildProcess::ChildProcess(const std::vector<std::string>& argv, std::size_t max_lines) : max_lines_(max_lines) {
  int in[2], out[2];
  if (::pipe(in) != 0 || ::pipe(out) != 0) throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, in[0], 0);
  posix_spawn_file_actions_adddup2(&fa, out[1], 1);
  posix_spawn_file_actions_addclose(&fa, in[1]);
  posix_spawn_file_actions_addclose(&fa, out[0]);
  // Its own process group: a Ctrl-C at the terminal reaches only us, and we
  // stop the child in order (perceptd closes the link before the firmware).
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int rc = posix_spawn(&pid_, args[0], &fa, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  ::close(in[0]);
  ::close(out[1]);
  if (rc != 0) {
    ::close(in[1]);
    ::close(out[0]);
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
  }
  in_ = in[1];
  out_ = out[0];
  reader_ = std::thread([this] { read_loop(); });
}

ChildProcess::~ChildProcess() {
  finish();
  reader_.join();
  ::close(out_);
}

int ChildProcess::finish() {
  if (in_ >= 0) ::close(in_);
  in_ = -1;
  int status = 0;
  for (int i = 0; i < 200 && !reaped_; ++i) {
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      reaped_ = true;
      exit_status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  if (!reaped_) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &status, 0);
    reaped_ = true;
    exit_status_ = -1;
  }
  return exit_status_;
}

void ChildProcess::send_line(const std::string& line) {
  const std::string l = line + "\n";
  if (::write(in_, l.data(), l.size()) != static_cast<ssize_t>(l.size())) {
    throw std::runtime_error("write to child failed");
  }
}

void ChildProcess::read_loop() {
  std::string buf;
  char chunk[4096];
  for (;;) {
    const ssize_t n = ::read(out_, chunk, sizeof chunk);
    if (n <= 0) break;
    buf.append(chunk, static_cast<std::size_t>(n));
    std::lock_guard lock(mutex_);
    for (auto nl = buf.find('\n'); nl != std::string::npos; nl = buf.find('\n')) {
      lines_.push_back(buf.substr(0, nl));
      buf.erase(0, nl + 1);
      if (max_lines_ > 0 && lines_.size() > 2 * max_lines_) {  // drop in batches, not per line
        const std::size_t old = lines_.size() - max_lines_;
        lines_.erase(lines_.begin(), lines_.begin() + static_cast<std::ptrdiff_t>(old));
        dropped_ += old;
      }
    }
    cv_.notify_all();
  }
  std::lock_guard lock(mutex_);
  eof_ = true;
  cv_.notify_all();
}

std::optional<std::string> ChildProcess::wait_for(const std::function<bool(const std::string&)>& pred,
                                                  std::chrono::milliseconds timeout, std::size_t from) {
  std::unique_lock lock(mutex_);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::size_t i = from;  // counts dropped lines too
  const auto scan = [&]() -> std::optional<std::string> {
    for (i = std::max(i, dropped_); i < dropped_ + lines_.size(); ++i) {
      if (pred(lines_[i - dropped_])) return lines_[i - dropped_];
    }
    return std::nullopt;
  };
  for (;;) {
    if (auto hit = scan()) return hit;
    if (eof_ || cv_.wait_until(lock, deadline) == std::cv_status::timeout) return scan();
  }
}

std::vector<std::string> ChildProcess::lines() const {
  std::lock_guard lock(mutex_);
  return lines_;
}

std::size_t ChildProcess::line_count() const {
  std::lock_guard lock(mutex_);
  return dropped_ + lines_.size();
}

bool ChildProcess::running() {
  int status = 0;
  if (!reaped_ && ::waitpid(pid_, &status, WNOHANG) == pid_) {
    reaped_ = true;
    exit_status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  return !reaped_;
}

}  // namespace percept::process
