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

template <class F>
void parallelFor(size_t count, F&& f) {
  const size_t threads = std::min<size_t>(std::max(1u, std::thread::hardware_concurrency()), count);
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
  std::vector<std::thread> helpers;
  for (size_t t = 1; t < threads; ++t) helpers.emplace_back(work, t);
  work(0);
  for (std::thread& h : helpers) h.join();
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
}

}  // namespace sf
