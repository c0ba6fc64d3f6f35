#include "core/quad/parallel_cycles.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace sketchlift::quad {
namespace {

TEST(ParallelCycles, EveryIndexRunsOnce) {
  for (int threads : {1, 2, 8, 0}) {
    std::vector<std::atomic<int>> runs(101);
    parallel_cycles(101, threads, [&](int i) { runs[static_cast<size_t>(i)].fetch_add(1); });
    for (size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].load(), 1) << "threads " << threads << " index " << i;
  }
  parallel_cycles(0, 4, [](int) { FAIL() << "no job for n = 0"; });
}

TEST(ParallelCycles, RethrowsTheLowestFailingIndexAfterEveryLowerOneRan) {
  for (int threads : {1, 2, 4}) {
    std::vector<std::atomic<int>> runs(40);
    try {
      parallel_cycles(40, threads, [&](int i) {
        runs[static_cast<size_t>(i)].fetch_add(1);
        // The later failure comes first in time: the lower index still wins.
        if (i == 31) throw std::runtime_error("31");
        if (i == 17) {
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
          throw std::runtime_error("17");
        }
      });
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "17") << "threads " << threads;
    }
    for (int i = 0; i <= 17; ++i) EXPECT_EQ(runs[static_cast<size_t>(i)].load(), 1) << i;
  }
}

TEST(ParallelCycles, ConcurrentCallsShareOneBudgetOfCores) {
  const int cores = layout_thread_count(0);
  EXPECT_EQ(cores, std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
  EXPECT_EQ(layout_thread_count(3), 3);
  // Six callers at once, each asking for eight threads. Helpers start only while fewer than
  // `cores` threads are in: at most the six callers plus the cores - 1 helpers taken before
  // the last caller came run at once (not 6 * 8).
  std::atomic<int> running{0}, most{0};
  auto job = [&](int) {
    const int now = running.fetch_add(1) + 1;
    int m = most.load();
    while (now > m && !most.compare_exchange_weak(m, now)) {}
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    running.fetch_sub(1);
  };
  std::vector<std::thread> callers;
  for (int k = 0; k < 6; ++k) callers.emplace_back([&] { parallel_cycles(30, 8, job); });
  for (std::thread& t : callers) t.join();
  EXPECT_LE(most.load(), 6 + cores - 1);
  // Alone, a call takes as many threads as it asks for, up to the cores.
  most = 0;
  parallel_cycles(20, 8, job);
  EXPECT_LE(most.load(), cores);
}

}  // namespace
}  // namespace sketchlift::quad
