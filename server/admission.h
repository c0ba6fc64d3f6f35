// server/admission.h — bounds how many solves run at once and how many may wait.
#pragma once
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <optional>

namespace sketchlift::server {

/// A counting gate: at most `max_running` holders of a Slot, at most `max_waiting`
/// callers blocked in enter(). Everything past that is refused at once (the caller answers
/// 503 + Retry-After), so overload sheds load instead of piling up threads.
class Admission {
 public:
  Admission(std::size_t max_running, std::size_t max_waiting);

  /// RAII: holding one means a solve may run; its destructor frees the slot.
  class Slot {
   public:
    explicit Slot(Admission* owner) : owner_(owner) {}
    Slot(Slot&& other) noexcept : owner_(other.owner_) { other.owner_ = nullptr; }
    Slot& operator=(Slot&&) = delete;
    Slot(const Slot&) = delete;
    ~Slot();

   private:
    Admission* owner_;
  };

  /// A slot, waiting in the queue up to `max_wait` if all are taken; nullopt when the
  /// queue is full, when the wait runs out, or once close() was called.
  std::optional<Slot> enter(std::chrono::steady_clock::duration max_wait);

  /// Refuse every later enter() (draining). Running and queued solves are unaffected.
  void close();
  /// Blocks until no slot is held and nobody waits, or until `timeout`; true if idle.
  bool wait_idle(std::chrono::steady_clock::duration timeout);

  std::size_t running() const;
  std::size_t waiting() const;

 private:
  void leave();

  const std::size_t max_running_;
  const std::size_t max_waiting_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::size_t running_ = 0;
  std::size_t waiting_ = 0;
  bool closed_ = false;
};

}  // namespace sketchlift::server
