#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>

namespace gridsweep {

/// Thrown by Deadline::check() once the deadline has passed or the work was
/// cancelled; the planner lets it through to the caller unchanged.
class DeadlineExceeded : public std::runtime_error {
 public:
  DeadlineExceeded() : std::runtime_error("planning deadline exceeded") {}
};

/// Cooperative cancellation: long loops call check() every few iterations.
/// A default-constructed Deadline never expires.
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  Deadline() = default;
  explicit Deadline(Clock::time_point at, const std::atomic<bool>* cancelled = nullptr)
      : at_(at), cancelled_(cancelled) {}
  static Deadline after(std::chrono::milliseconds budget, const std::atomic<bool>* cancelled = nullptr) {
    return Deadline(Clock::now() + budget, cancelled);
  }

  bool passed() const {
    if (cancelled_ != nullptr && cancelled_->load(std::memory_order_relaxed)) return true;
    return at_ != Clock::time_point::max() && Clock::now() >= at_;
  }
  void check() const {
    if (passed()) throw DeadlineExceeded();
  }
  Clock::time_point at() const { return at_; }
  /// The same cancellation with its time brought forward to `at` (kept
  /// when it is sooner already).
  Deadline sooner(Clock::time_point at) const { return Deadline(std::min(at, at_), cancelled_); }

 private:
  Clock::time_point at_ = Clock::time_point::max();
  const std::atomic<bool>* cancelled_ = nullptr;
};

}  // namespace gridsweep
