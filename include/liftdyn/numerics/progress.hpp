#pragma once
/// \file progress.hpp
/// Progress reports of long parallel loops (Monte Carlo samples, Sobol rows, batches of designs). The
/// caller passes a callback; the loop counts the items its workers finish (any thread) and the callback
/// receives (items done, items in all) on the thread that started the loop, never concurrently: once at
/// the start, at most once per interval while the work runs, and once at the end with done == total.
/// The calls are only observers: the results are the same bit for bit with and without a callback, and
/// without one nothing is counted or timed.
///
/// Cancellation: a callback that throws stops the work. Every worker stops at its next counted item,
/// the loop waits for all of them, and the callback's exception reaches the loop's caller (the Python
/// module raises KeyboardInterrupt this way, and a Python callback's own exception).

#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <functional>
#include <thread>

namespace liftdyn::numerics {

/// What a caller of a long computation passes. Empty `report`: no reports.
struct Progress {
  /// Receives (items done, items in all); done never decreases between calls of one loop.
  std::function<void(std::uint64_t done, std::uint64_t total)> report;
  /// Least time between two reports while the work runs (the first and the last are always made).
  std::chrono::nanoseconds interval = std::chrono::milliseconds(100);
};

/// The counter of one loop; see the file comment. Made on the thread that runs the loop (its owner),
/// which reports; advance() may be called from any thread.
class ProgressReporter {
 public:
  /// Reports (0, total) when `progress.report` is set; what it throws propagates.
  ProgressReporter(const Progress& progress, std::uint64_t total);
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  /// Whether there is a callback (otherwise every member below does nothing).
  bool active() const { return active_; }
  std::chrono::nanoseconds interval() const { return progress_.interval; }

  /// Counts `items` more done (any thread). On the owner, reports when one interval has passed since
  /// the last report. Once the callback has thrown, it throws a private type (not a std::exception, so
  /// the work's own handlers let it pass) to end the caller's block; parallel_for() then rethrows the
  /// callback's exception.
  void advance(std::uint64_t items) {
    if (!active_) return;
    done_.fetch_add(items, std::memory_order_relaxed);
    if (std::this_thread::get_id() == owner_) poll();
    if (stopped_.load(std::memory_order_relaxed)) throw Stop{};
  }

  /// On the owner: reports when due. An exception of the callback is kept (rethrow()), and every later
  /// advance() stops its worker.
  void poll();
  /// Whether the callback has thrown.
  bool stopped() const { return stopped_.load(); }
  /// Rethrows the callback's exception, if it threw (after the workers have stopped).
  void rethrow() const;
  /// On the owner, after the work ran to its end: reports (total, total) unless that was the last
  /// report; what it throws propagates.
  void finish();

 private:
  struct Stop {};
  void report(std::uint64_t done);

  Progress progress_;
  std::uint64_t total_;
  bool active_;
  std::thread::id owner_ = std::this_thread::get_id();
  std::atomic<std::uint64_t> done_{0};
  std::atomic<bool> stopped_{false};
  std::exception_ptr error_;                      // written by the owner before stopped_ is set
  std::chrono::steady_clock::time_point last_{};  // of the last report (owner only)
  std::uint64_t reported_ = 0;                    // done of the last report (owner only)
};

}  // namespace liftdyn::numerics
