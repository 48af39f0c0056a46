#pragma once
// FanoutPool: hands each frame's sends to several threads at once. The
// kernel's work for one TCP send on loopback is 4-10 us on this class of
// machine, so a thousand clients are 5 ms or more of one core per frame;
// split over `threads` cores they are that much sooner out. run() is a
// fork-join on the calling thread: the caller takes the first share and
// returns when every share is done, so nothing else runs on the sessions
// meanwhile.

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace percept::net {

class FanoutPool {
 public:
  explicit FanoutPool(unsigned threads);  // 1: everything on the caller
  ~FanoutPool();
  FanoutPool(const FanoutPool&) = delete;
  FanoutPool& operator=(const FanoutPool&) = delete;

  // Calls `work(i)` for each i in [0, count), in contiguous shares.
  void run(std::size_t count, const std::function<void(std::size_t)>& work);
  unsigned threads() const { return static_cast<unsigned>(workers_.size()) + 1; }

 private:
  void worker(unsigned index);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(std::size_t)>* work_ = nullptr;
  std::size_t count_ = 0;
  std::uint64_t generation_ = 0;
  unsigned pending_ = 0;
  bool stopping_ = false;
};

}  // namespace percept::net
