#include "core/deadline.h"

#include <cmath>
#include <limits>

// Sanitizer builds run the same code several times slower, so CMake stretches every deadline
// there by SKETCHLIFT_TIME_SCALE (README, "Sanitizers and fuzzers"); elsewhere it is 1.
#ifndef SKETCHLIFT_TIME_SCALE
#define SKETCHLIFT_TIME_SCALE 1
#endif

namespace sketchlift {

Deadline::Deadline(double seconds, const std::atomic<bool>* cancel) : cancel_(cancel) {
  if (std::isfinite(seconds) && seconds > 0) {
    limited_ = true;
    end_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                              std::chrono::duration<double>(seconds * SKETCHLIFT_TIME_SCALE));
  }
}

bool Deadline::expired() const noexcept {
  if (cancel_ && cancel_->load(std::memory_order_relaxed)) return true;
  return limited_ && Clock::now() >= end_;
}

double Deadline::remaining_seconds() const noexcept {
  if (!limited_) return std::numeric_limits<double>::infinity();
  return std::chrono::duration<double>(end_ - Clock::now()).count();
}

void Deadline::check(const char* stage) const {
  if (cancel_ && cancel_->load(std::memory_order_relaxed))
    throw DeadlineExceeded(std::string("cancelled during ") + stage);
  if (limited_ && Clock::now() >= end_)
    throw DeadlineExceeded(std::string("compute deadline ran out during ") + stage);
}

}  // namespace sketchlift
