#include "pty/pty_bridge.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace percept::sim {

namespace {
[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("pty: " + what + ": " + std::strerror(errno));
}
}  // namespace

PtyBridge::~PtyBridge() { close(); }

void PtyBridge::open() {
  close();
  master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (master_ < 0) fail("posix_openpt");
  if (::grantpt(master_) != 0 || ::unlockpt(master_) != 0) fail("grantpt/unlockpt");
  const char* name = ::ptsname(master_);
  if (!name) fail("ptsname");
  slave_path_ = name;
  slave_keepalive_ = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (slave_keepalive_ < 0) fail("open " + slave_path_);
  termios tio{};
  if (::tcgetattr(slave_keepalive_, &tio) != 0) fail("tcgetattr");
  ::cfmakeraw(&tio);
  ::cfsetispeed(&tio, B115200);
  ::cfsetospeed(&tio, B115200);
  if (::tcsetattr(slave_keepalive_, TCSANOW, &tio) != 0) fail("tcsetattr");
  if (!link_path_.empty()) {
    ::unlink(link_path_.c_str());
    if (::symlink(slave_path_.c_str(), link_path_.c_str()) != 0) fail("symlink " + link_path_);
  }
}

void PtyBridge::close() {
  if (master_ >= 0) ::close(master_);
  if (slave_keepalive_ >= 0) ::close(slave_keepalive_);
  master_ = slave_keepalive_ = -1;
  if (!link_path_.empty()) ::unlink(link_path_.c_str());
  out_.clear();
}

std::size_t PtyBridge::read(std::uint8_t* buf, std::size_t cap) {
  if (master_ < 0) return 0;
  const ssize_t n = ::read(master_, buf, cap);
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

void PtyBridge::write(const std::uint8_t* data, std::size_t n) {
  if (master_ < 0) return;
  out_.insert(out_.end(), data, data + n);
  while (out_.size() > kMaxQueued) {
    out_.pop_front();
    ++dropped_;
  }
}

void PtyBridge::flush() {
  std::uint8_t chunk[512];
  while (master_ >= 0 && !out_.empty()) {
    const std::size_t n = std::min(out_.size(), sizeof chunk);
    std::copy_n(out_.begin(), n, chunk);
    const ssize_t w = ::write(master_, chunk, n);
    if (w <= 0) return;  // full (EAGAIN): try again later
    out_.erase(out_.begin(), out_.begin() + w);
  }
}

}  // namespace percept::sim
