#include "server/admission.h"

#include <algorithm>

namespace sketchlift::server {

Admission::Admission(std::size_t max_running, std::size_t max_waiting)
    : max_running_(std::max<std::size_t>(1, max_running)), max_waiting_(max_waiting) {}

Admission::Slot::~Slot() {
  if (owner_) owner_->leave();
}

std::optional<Admission::Slot> Admission::enter(std::chrono::steady_clock::duration max_wait) {
  std::unique_lock lock(mutex_);
  if (closed_) return std::nullopt;
  if (running_ < max_running_ && waiting_ == 0) {
    ++running_;
    return Slot(this);
  }
  if (waiting_ >= max_waiting_) return std::nullopt;
  ++waiting_;
  const bool got = changed_.wait_for(lock, max_wait, [&] { return running_ < max_running_; });
  --waiting_;
  if (!got) {
    changed_.notify_all();
    return std::nullopt;
  }
  ++running_;
  return Slot(this);
}

void Admission::leave() {
  {
    std::lock_guard lock(mutex_);
    --running_;
  }
  changed_.notify_all();
}

void Admission::close() {
  std::lock_guard lock(mutex_);
  closed_ = true;
}

bool Admission::wait_idle(std::chrono::steady_clock::duration timeout) {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return running_ == 0 && waiting_ == 0; });
}

std::size_t Admission::running() const {
  std::lock_guard lock(mutex_);
  return running_;
}

std::size_t Admission::waiting() const {
  std::lock_guard lock(mutex_);
  return waiting_;
}

}  // namespace sketchlift::server
