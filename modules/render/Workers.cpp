#include "render/Workers.h"

#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace sf::render::detail {

namespace {

thread_local bool insideJob = false;

// hardware_concurrency - 1 helpers, started on first use, joined at exit.
class Workers {
public:
  Workers() {
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned k = 1; k < cores; ++k) helpers_.emplace_back([this, k] { serve(k); });
    failures_.resize(cores);
  }

  ~Workers() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& h : helpers_) h.join();
  }

  size_t threads() const { return helpers_.size() + 1; }

  void run(size_t threads, void (*call)(void*, size_t), void* context) {
    std::lock_guard<std::mutex> oneJob(busy_);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      call_ = call, context_ = context, threads_ = threads;
      pending_ = threads - 1;
      ++generation_;
      std::fill(failures_.begin(), failures_.end(), nullptr);
    }
    wake_.notify_all();
    runSlot(0);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
    for (const std::exception_ptr& failure : failures_)
      if (failure) std::rethrow_exception(failure);
  }

private:
  void runSlot(size_t thread) {
    insideJob = true;
    try {
      call_(context_, thread);
    } catch (...) {
      failures_[thread] = std::current_exception();
    }
    insideJob = false;
  }

  void serve(size_t thread) {
    size_t seen = 0;
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      if (thread >= threads_) continue;  // a job of fewer threads
      lock.unlock();
      runSlot(thread);
      lock.lock();
      if (--pending_ == 0) done_.notify_one();
    }
  }

  std::mutex busy_;   // one job at a time
  std::mutex mutex_;  // the fields below
  std::condition_variable wake_, done_;
  std::vector<std::thread> helpers_;
  std::vector<std::exception_ptr> failures_;
  void (*call_)(void*, size_t) = nullptr;
  void* context_ = nullptr;
  size_t threads_ = 0, pending_ = 0, generation_ = 0;
  bool stopping_ = false;
};

Workers& workers() {
  static Workers pool;
  return pool;
}

}  // namespace

size_t workerThreads() { return insideJob ? 1 : workers().threads(); }

void runOnWorkers(size_t threads, void (*call)(void*, size_t), void* context) { workers().run(threads, call, context); }

}  // namespace sf::render::detail
