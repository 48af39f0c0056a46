#include "net/fanout_pool.hpp"

namespace percept::net {

namespace {

// Share `index` of `shares` of [0, count).
std::pair<std::size_t, std::size_t> share(std::size_t count, unsigned shares, unsigned index) {
  return {count * index / shares, count * (index + 1) / shares};
}

}  // namespace

FanoutPool::FanoutPool(unsigned threads) {
  for (unsigned i = 1; i < threads; ++i) workers_.emplace_back([this, i] { worker(i); });
}

FanoutPool::~FanoutPool() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  start_.notify_all();
  for (auto& t : workers_) t.join();
}

void FanoutPool::run(std::size_t count, const std::function<void(std::size_t)>& work) {
  const unsigned shares = threads();
  if (shares == 1 || count < 2 * shares) {  // a few clients are not worth waking a thread
    for (std::size_t i = 0; i < count; ++i) work(i);
    return;
  }
  {
    const std::lock_guard lock(mutex_);
    work_ = &work;
    count_ = count;
    pending_ = shares - 1;
    ++generation_;
  }
  start_.notify_all();
  const auto [from, to] = share(count, shares, 0);
  for (std::size_t i = from; i < to; ++i) work(i);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return pending_ == 0; });
  work_ = nullptr;
}

void FanoutPool::worker(unsigned index) {
  std::uint64_t seen = 0;
  for (;;) {
    const std::function<void(std::size_t)>* work = nullptr;
    std::size_t count = 0;
    {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      work = work_;
      count = count_;
    }
    const auto [from, to] = share(count, threads(), index);
    for (std::size_t i = from; i < to; ++i) (*work)(i);
    {
      const std::lock_guard lock(mutex_);
      --pending_;
    }
    done_.notify_one();
  }
}

}  // namespace percept::net
