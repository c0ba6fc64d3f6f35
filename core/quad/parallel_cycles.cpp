// core/quad/parallel_cycles.cpp — a shared thread budget and an ordered work queue.
#include "core/quad/parallel_cycles.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace sketchlift::quad {
namespace {

int hardware_threads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

/// Threads inside parallel_cycles right now, over every call of the process.
std::atomic<int> busy{0};

/// Up to `want` extra threads while `busy` stays at most the core count.
int take_helpers(int want) {
  const int cores = hardware_threads();
  int taken = 0;
  int b = busy.load();
  while (taken < want) {
    if (b >= cores) break;
    if (busy.compare_exchange_weak(b, b + 1)) {
      ++taken;
      ++b;
    }
  }
  return taken;
}

}  // namespace

int layout_thread_count(int requested) { return requested > 0 ? requested : hardware_threads(); }

void parallel_cycles(int n, int threads, const std::function<void(int)>& job) {
  if (n <= 0) return;
  busy.fetch_add(1);  // the caller
  const int helpers = take_helpers(std::min(layout_thread_count(threads), n) - 1);
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::mutex m;
  int failed_index = n;
  std::exception_ptr failure;
  const int cores = hardware_threads();
  auto work = [&](bool helper) {
    for (;;) {
      if (failed.load()) return;
      // A helper gives its thread back, between two jobs, once other calls need it.
      if (helper && busy.load() > cores) return;
      const int i = next.fetch_add(1);
      if (i >= n) return;
      try {
        job(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(m);
        if (i < failed_index) {
          failed_index = i;
          failure = std::current_exception();
        }
        failed.store(true);
      }
    }
  };
  std::vector<std::thread> pool;
  try {
    pool.reserve(static_cast<size_t>(helpers));
    for (int k = 0; k < helpers; ++k)
      pool.emplace_back([&] {
        work(true);
        busy.fetch_sub(1);
      });
  } catch (const std::exception&) {
    // No more threads to be had: the ones started and the caller do the work.
  }
  busy.fetch_sub(helpers - static_cast<int>(pool.size()));
  work(false);
  for (std::thread& t : pool) t.join();
  busy.fetch_sub(1);
  if (failure) std::rethrow_exception(failure);
}

}  // namespace sketchlift::quad
