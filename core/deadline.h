// core/deadline.h — cooperative cancellation for long solves.
#pragma once
#include <atomic>
#include <chrono>
#include <string>

#include "core/errors.h"

namespace sketchlift {

/// A point in time after which a solve must stop, plus an optional external cancel flag
/// (set by the server when it shuts down). Solvers call `check()` inside their loops;
/// it throws DeadlineExceeded once the time is up. Copyable and cheap to pass by const&.
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  /// No limit at all.
  Deadline() = default;
  /// Expires `seconds` from now (<= 0 or non-finite: no limit).
  explicit Deadline(double seconds, const std::atomic<bool>* cancel = nullptr);

  static Deadline never() { return Deadline(); }

  bool expired() const noexcept;
  /// Seconds left (infinity without a limit).
  double remaining_seconds() const noexcept;
  /// Throws DeadlineExceeded naming `stage` once expired or cancelled.
  void check(const char* stage = "solve") const;

 private:
  bool limited_ = false;
  Clock::time_point end_{};
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace sketchlift
