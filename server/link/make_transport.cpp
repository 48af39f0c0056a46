#include <climits>
#include <cstdlib>
#include <string>

#include "link/transport.hpp"

namespace percept::link {

std::unique_ptr<Transport> make_transport(const std::string& path, const std::string& kind, int baud) {
  if (kind == "termios") return make_termios_transport(path, baud);
  if (kind == "serialport") return make_serialport_transport(path, baud);
  if (kind != "auto") throw LinkError("unknown transport '" + kind + "' (auto|termios|serialport)");
  // A pty (or a link to one) has no sysfs entry, so libserialport cannot
  // open it; it may not exist yet (reconnect), so decide by name too.
  char resolved[PATH_MAX];
  const std::string real = ::realpath(path.c_str(), resolved) ? resolved : path;
  const bool pty = real.rfind("/dev/pts/", 0) == 0 || real.rfind("/dev/pty", 0) == 0 ||
                   real.rfind("/dev/", 0) != 0;
  return pty ? make_termios_transport(path, baud) : make_serialport_transport(path, baud);
}

}  // namespace percept::link
