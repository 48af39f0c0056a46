#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "link/transport.hpp"

namespace percept::link {
namespace {

speed_t speed_of(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    default: throw LinkError("unsupported baud rate " + std::to_string(baud));
  }
}

class TermiosTransport final : public Transport {
 public:
  TermiosTransport(std::string path, int baud) : path_(std::move(path)), speed_(speed_of(baud)) {}
  ~TermiosTransport() override { close(); }

  void open() override {
    close();
    fd_ = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) throw LinkError(path_ + ": cannot open: " + std::strerror(errno));
    termios tio{};
    if (::tcgetattr(fd_, &tio) != 0) {
      const int e = errno;
      close();
      throw LinkError(path_ + ": not a terminal: " + std::strerror(e));
    }
    ::cfmakeraw(&tio);
    tio.c_cflag |= CLOCAL | CREAD;
    tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
    ::cfsetispeed(&tio, speed_);
    ::cfsetospeed(&tio, speed_);
    tio.c_cc[VMIN] = 0;
    tio.c_cc[VTIME] = 0;
    ::tcsetattr(fd_, TCSANOW, &tio);
    ::tcflush(fd_, TCIOFLUSH);
  }

  void close() override {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

  bool is_open() const override { return fd_ >= 0; }

  std::size_t read(std::uint8_t* buf, std::size_t cap, std::chrono::milliseconds timeout) override {
    if (fd_ < 0) throw LinkError(path_ + ": not open");
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(timeout.count()));
    if (r < 0) {
      if (errno == EINTR) return 0;
      throw LinkError(path_ + ": poll: " + std::strerror(errno));
    }
    if (r == 0) return 0;
    const ssize_t n = ::read(fd_, buf, cap);
    if (n > 0) return static_cast<std::size_t>(n);
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
    // 0 bytes after POLLIN/POLLHUP, or EIO: the other end hung up.
    throw LinkError(path_ + ": port closed" + (n < 0 ? std::string(": ") + std::strerror(errno) : ""));
  }

  void write(const std::uint8_t* data, std::size_t n) override {
    std::size_t done = 0;
    while (done < n) {
      if (fd_ < 0) throw LinkError(path_ + ": not open");
      const ssize_t w = ::write(fd_, data + done, n - done);
      if (w > 0) {
        done += static_cast<std::size_t>(w);
        continue;
      }
      if (w < 0 && (errno == EAGAIN || errno == EINTR)) {
        pollfd p{fd_, POLLOUT, 0};
        if (::poll(&p, 1, 100) <= 0) throw LinkError(path_ + ": write timed out");
        continue;
      }
      throw LinkError(path_ + ": write: " + std::strerror(errno));
    }
  }

  std::string describe() const override { return path_ + " (termios)"; }

 private:
  std::string path_;
  speed_t speed_;
  int fd_ = -1;
};

}  // namespace

std::unique_ptr<Transport> make_termios_transport(const std::string& path, int baud) {
  return std::make_unique<TermiosTransport>(path, baud);
}

}  // namespace percept::link
