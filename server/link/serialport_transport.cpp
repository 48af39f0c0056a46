#include <libserialport.h>

#include "link/transport.hpp"

namespace percept::link {
namespace {

std::string last_error() {
  char* msg = sp_last_error_message();
  std::string s = msg ? msg : "unknown error";
  sp_free_error_message(msg);
  return s;
}

class SerialportTransport final : public Transport {
 public:
  SerialportTransport(std::string path, int baud) : path_(std::move(path)), baud_(baud) {}
  ~SerialportTransport() override { close(); }

  void open() override {
    close();
    if (sp_get_port_by_name(path_.c_str(), &port_) != SP_OK) {
      port_ = nullptr;
      throw LinkError(path_ + ": no such serial port (" + last_error() + ")");
    }
    if (sp_open(port_, SP_MODE_READ_WRITE) != SP_OK) {
      const std::string e = last_error();
      close();
      throw LinkError(path_ + ": cannot open: " + e);
    }
    if (sp_set_baudrate(port_, baud_) != SP_OK || sp_set_bits(port_, 8) != SP_OK ||
        sp_set_parity(port_, SP_PARITY_NONE) != SP_OK || sp_set_stopbits(port_, 1) != SP_OK ||
        sp_set_flowcontrol(port_, SP_FLOWCONTROL_NONE) != SP_OK) {
      const std::string e = last_error();
      close();
      throw LinkError(path_ + ": cannot set 8N1 at " + std::to_string(baud_) + " baud: " + e);
    }
    sp_flush(port_, SP_BUF_BOTH);
    open_ = true;
  }

  void close() override {
    if (port_) {
      if (open_) sp_close(port_);
      sp_free_port(port_);
    }
    port_ = nullptr;
    open_ = false;
  }

  bool is_open() const override { return open_; }

  std::size_t read(std::uint8_t* buf, std::size_t cap, std::chrono::milliseconds timeout) override {
    if (!open_) throw LinkError(path_ + ": not open");
    const sp_return r = sp_blocking_read_next(port_, buf, cap, static_cast<unsigned>(timeout.count()));
    if (r < 0) throw LinkError(path_ + ": read: " + last_error());
    return static_cast<std::size_t>(r);
  }

  void write(const std::uint8_t* data, std::size_t n) override {
    if (!open_) throw LinkError(path_ + ": not open");
    const sp_return r = sp_blocking_write(port_, data, n, 200);
    if (r < 0 || static_cast<std::size_t>(r) != n) throw LinkError(path_ + ": write: " + last_error());
  }

  std::string describe() const override { return path_ + " (libserialport)"; }

 private:
  std::string path_;
  int baud_;
  sp_port* port_ = nullptr;
  bool open_ = false;
};

}  // namespace

std::unique_ptr<Transport> make_serialport_transport(const std::string& path, int baud) {
  return std::make_unique<SerialportTransport>(path, baud);
}

}  // namespace percept::link
