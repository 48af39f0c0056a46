#pragma once
// Internal: Asio operations made blocking with a deadline. Not part of the
// library's interface (it would bring Asio into every user's build).

#include <fcntl.h>

#include <chrono>
#include <utility>  // Boost 1.74 Asio uses std::exchange without including it

#include <boost/asio.hpp>

namespace percept::client::detail {

namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;

// Starts an operation with `start(done)` (its handler sets `done`), runs `io`
// until it completes or `deadline` passes, then `cancel()`s it and lets its
// handler run (with operation_aborted unless it had just completed). True
// when it completed before the deadline.
template <class Start, class Cancel>
bool run_until(asio::io_context& io, Clock::time_point deadline, Start&& start, Cancel&& cancel) {
  bool done = false;
  io.restart();
  start(done);
  while (!done && io.run_one_until(deadline) > 0) {
  }
  if (done) return true;
  cancel();
  io.restart();
  while (!done && io.run_one() > 0) {
  }
  return false;
}

// A program the user starts must not inherit our sockets (Asio leaves them inheritable).
inline void close_on_exec(int fd) { ::fcntl(fd, F_SETFD, FD_CLOEXEC); }

inline Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace percept::client::detail
