#pragma once
// Transport: a byte pipe to the firmware. Two implementations: libserialport
// for real serial ports, POSIX termios for ptys (libserialport needs a sysfs
// tty entry, which a pty lacks) and any other tty.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

namespace percept::link {

// The port cannot be opened, or it went away.
class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Transport {
 public:
  virtual ~Transport() = default;
  virtual void open() = 0;   // throws LinkError
  virtual void close() = 0;
  virtual bool is_open() const = 0;
  // Waits up to `timeout` for bytes; returns how many were read (0 on
  // timeout). Throws LinkError when the port is gone.
  virtual std::size_t read(std::uint8_t* buf, std::size_t cap, std::chrono::milliseconds timeout) = 0;
  // Writes all bytes; throws LinkError when the port is gone.
  virtual void write(const std::uint8_t* data, std::size_t n) = 0;
  virtual std::string describe() const = 0;
};

std::unique_ptr<Transport> make_termios_transport(const std::string& path, int baud);
std::unique_ptr<Transport> make_serialport_transport(const std::string& path, int baud);

// kind: "termios", "serialport" or "auto" (termios for ptys and symlinks to
// them, libserialport otherwise). Throws LinkError for an unknown kind.
std::unique_ptr<Transport> make_transport(const std::string& path, const std::string& kind, int baud);

}  // namespace percept::link
