#include "core/ParallelFor.h"

#include <atomic>
#include <condition_variable>
#include <mutex>

namespace sf::detail {
namespace {

// Helper threads that wait for the next call. Never destroyed: they block on
// a condition variable until the process exits.
class Pool {
public:
  static Pool& instance() {
    static Pool* pool = new Pool;  // outlives every static destructor
    return *pool;
  }

  // True when this call got the pool (false: another call holds it).
  bool tryStart(size_t threads, HelperThreads::Work work, void* context) {
    if (busy_.exchange(true, std::memory_order_acquire)) return false;
    std::unique_lock<std::mutex> lock(mutex_);
    try {
      while (helpers_ + 1 < threads) {
        const size_t index = helpers_ + 1;
        // It serves the call about to start: the next generation.
        std::thread([this, index, seen = generation_] { serve(index, seen); }).detach();
        ++helpers_;
      }
    } catch (...) {  // no thread to be had: the caller's fresh threads fail as before
      busy_.store(false, std::memory_order_release);
      return false;
    }
    work_ = work;
    context_ = context;
    threads_ = threads;
    running_ = threads - 1;
    ++generation_;
    lock.unlock();
    wake_.notify_all();
    return true;
  }

  void wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return running_ == 0; });
    work_ = nullptr;
    lock.unlock();
    busy_.store(false, std::memory_order_release);
  }

private:
  void serve(size_t index, size_t seen) {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return generation_ != seen; });
      seen = generation_;
      if (index >= threads_) continue;  // this call needs fewer threads
      const HelperThreads::Work work = work_;
      void* context = context_;
      lock.unlock();
      work(context, index);
      lock.lock();
      if (--running_ == 0) done_.notify_one();
    }
  }

  std::atomic<bool> busy_{false};
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  size_t helpers_ = 0;  // detached threads serving the calls
  HelperThreads::Work work_ = nullptr;
  void* context_ = nullptr;
  size_t threads_ = 0, running_ = 0, generation_ = 0;
};

}  // namespace

unsigned cores() {
  static const unsigned count = std::max(1u, std::thread::hardware_concurrency());
  return count;
}

HelperThreads::HelperThreads(size_t threads, Work work, void* context) {
  if (threads <= 1) return;
  pooled_ = Pool::instance().tryStart(threads, work, context);
  if (pooled_) return;
  for (size_t t = 1; t < threads; ++t) fresh_.emplace_back(work, context, t);
}

HelperThreads::~HelperThreads() {
  if (pooled_) Pool::instance().wait();
  for (std::thread& t : fresh_) t.join();
}

}  // namespace sf::detail
