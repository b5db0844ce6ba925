#pragma once
// parallelFor (core/ParallelFor.h) on threads kept for the process: a frame
// of the cloud or the morph runs 5-7 parallel passes, and on these virtual
// machines starting and joining a thread costs 140-300 us, 1-2 ms a frame.
// Same contract: f(i) for i in [0, count), index i on thread i mod threads,
// independent items only (the results do not depend on the thread count);
// the first exception (of the lowest-numbered thread) is rethrown here.
// One job at a time (callers from other threads wait); a call from inside a
// job runs on the calling thread alone.
#include <algorithm>
#include <cstddef>

namespace sf::render {

namespace detail {
// Runs call(context, thread) on every one of `threads` threads (this one is 0).
void runOnWorkers(size_t threads, void (*call)(void*, size_t), void* context);
size_t workerThreads();  // the calling thread plus the kept helpers
}  // namespace detail

template <class F>
void runOnWorkers(size_t count, F&& f) {
  const size_t threads = std::min(detail::workerThreads(), count);
  if (threads <= 1) {
    for (size_t i = 0; i < count; ++i) f(i);
    return;
  }
  struct Job {
    F* f;
    size_t count, threads;
  } job{&f, count, threads};
  detail::runOnWorkers(threads, [](void* context, size_t thread) {
    const Job& j = *static_cast<Job*>(context);
    for (size_t i = thread; i < j.count; i += j.threads) (*j.f)(i);
  }, &job);
}

}  // namespace sf::render
