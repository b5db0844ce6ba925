// parallelFor: every index once, exceptions surfaced, and the kept helper
// threads serving calls one after another, from two threads and nested.
#include "core/ParallelFor.h"

#include <gtest/gtest.h>
#include <atomic>
#include <filesystem>
#include <mutex>
#include <numeric>
#include <set>
#include <stdexcept>
#include <thread>

namespace sf {
namespace {

size_t threadsOfThisProcess() {
  return size_t(std::distance(std::filesystem::directory_iterator("/proc/self/task"),
                              std::filesystem::directory_iterator()));
}

std::vector<int> squares(size_t count) {
  std::vector<int> out(count, -1);
  parallelFor(count, [&](size_t i) { out[i] = int(i * i); });
  return out;
}

TEST(ParallelFor, RunsEveryIndexOnceInManyCallsInARow) {
  for (size_t count : {0u, 1u, 2u, 3u, 1000u}) {
    for (int call = 0; call < 200; ++call) {
      const std::vector<int> out = squares(count);
      for (size_t i = 0; i < count; ++i) ASSERT_EQ(out[i], int(i * i)) << "count " << count << " call " << call;
    }
  }
}

TEST(ParallelFor, UsesTheMachinesCoresAndKeepsItsHelpers) {
  if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "one core";
  std::set<std::thread::id> first, second;
  std::mutex m;
  auto collect = [&](std::set<std::thread::id>& ids) {
    parallelFor(64, [&](size_t) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      std::lock_guard<std::mutex> lock(m);
      ids.insert(std::this_thread::get_id());
    });
  };
  collect(first);
  const size_t threadsBetweenCalls = threadsOfThisProcess();
  collect(second);
  EXPECT_GE(first.size(), 2u) << "both cores work";
  EXPECT_EQ(first, second) << "the same helper threads serve the next call";
  EXPECT_GE(threadsBetweenCalls, 2u) << "the helpers wait for the next call instead of ending";
  EXPECT_EQ(threadsOfThisProcess(), threadsBetweenCalls) << "no new thread per call";
}

TEST(ParallelFor, RethrowsTheFirstThreadsExceptionAfterAllStopped) {
  std::atomic<int> done{0};
  EXPECT_THROW(parallelFor(100, [&](size_t i) {
                 if (i == 7) throw std::runtime_error("item 7");
                 ++done;
               }),
               std::runtime_error);
  EXPECT_GE(done.load(), 50);
  EXPECT_EQ(squares(10)[9], 81) << "the helpers still serve after a failure";
}

TEST(ParallelFor, CallsFromTwoThreadsAndNestedCallsAllFinish) {
  std::atomic<long> total{0};
  auto nested = [&] {
    for (int call = 0; call < 50; ++call)
      parallelFor(8, [&](size_t i) {
        parallelFor(8, [&](size_t j) { total += long(i * 8 + j); });
      });
  };
  std::thread other(nested);
  nested();
  other.join();
  EXPECT_EQ(total.load(), 2L * 50 * (63 * 64 / 2));
}

}  // namespace
}  // namespace sf
