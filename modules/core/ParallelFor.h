#pragma once
// Runs f(i) for i in [0, count) on the machine's cores (this thread plus at
// most hardware_concurrency - 1 helpers, index i on thread i mod threads). For
// independent items only: each f(i) must touch nothing another one touches,
// so the results do not depend on the number of threads. The first exception
// thrown (by the lowest-numbered thread) is rethrown here once all threads
// have stopped.
#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace sf {

namespace detail {
// std::thread::hardware_concurrency(), asked once: glibc reads
// /sys/devices/system/cpu/online at every call.
unsigned cores();

// Runs work(context, t) for t in [1, threads) on helper threads and returns
// once all have finished (the caller runs t = 0 meanwhile, between the two
// calls). The helpers are kept for the next call: starting a thread cost more
// than many of the loops it served (a scan's pipeline made ~45). While
// another call holds them (two threads calling at once, or a nested call),
// fresh threads serve the call instead, as before.
class HelperThreads {
public:
  using Work = void (*)(void* context, size_t thread);
  HelperThreads(size_t threads, Work work, void* context);
  ~HelperThreads();  // waits for the helpers
  HelperThreads(const HelperThreads&) = delete;
  HelperThreads& operator=(const HelperThreads&) = delete;

private:
  bool pooled_ = false;
  std::vector<std::thread> fresh_;
};
}  // namespace detail

template <class F>
void parallelFor(size_t count, F&& f) {
  const size_t threads = std::min<size_t>(detail::cores(), count);
  if (threads <= 1) {
    for (size_t i = 0; i < count; ++i) f(i);
    return;
  }
  std::vector<std::exception_ptr> failures(threads);
  auto work = [&](size_t first) {
    try {
      for (size_t i = first; i < count; i += threads) f(i);
    } catch (...) {
      failures[first] = std::current_exception();
    }
  };
  {
    using Work = decltype(work);
    detail::HelperThreads helpers(
        threads, [](void* context, size_t t) { (*static_cast<Work*>(context))(t); }, &work);
    work(0);
  }
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
}

// f(range, first, last) for `ranges` contiguous ranges [first, last) of
// [0, count), side by side: a thread keeps its range's locality, and results
// gathered per range come out in order when joined range by range.
template <class F>
void parallelRanges(size_t count, size_t ranges, F&& f) {
  parallelFor(ranges, [&](size_t r) { f(r, count * r / ranges, count * (r + 1) / ranges); });
}

}  // namespace sf
