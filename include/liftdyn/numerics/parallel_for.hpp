#pragma once
/// \file parallel_for.hpp
/// A deterministic parallel loop over an index range for sweeps, grids, searches and design batches.
/// [0, count) is cut into chunks of consecutive indices, handed out in increasing order to whichever
/// thread is free (dynamic scheduling, so items of uneven cost keep every core busy). Each index writes
/// only its own results, so the output does not depend on the number of threads or on scheduling.
/// Exceptions are rethrown after every thread has joined: the one of the lowest failing index, and
/// every index below it has run, so the error a caller sees does not depend on timing either. A thread
/// the system cannot start (address space or process limits) is an error, not an abort: the threads
/// already started are joined and std::runtime_error says how many started.

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <future>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "liftdyn/numerics/progress.hpp"

namespace liftdyn::numerics {

/// Threads to use for `count` items: what is useful of `requested` (0 means all cores), at least 1 and
/// at most the hardware's thread count (std::thread::hardware_concurrency(), 1 when unknown) and count;
/// more would only add stacks, not speed. Throws std::invalid_argument for requested < 0.
inline int resolve_threads(int requested, std::size_t count, const char* caller) {
  if (requested < 0) {
    throw std::invalid_argument(std::string(caller) + ": threads must be >= 0 (0 = all cores), got " +
                                std::to_string(requested));
  }
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t wanted = requested == 0 ? cores : std::min(cores, static_cast<std::size_t>(requested));
  return static_cast<int>(std::min(wanted, std::max<std::size_t>(1, count)));
}

/// Chunks per thread that parallel_for() cuts a range into: enough that the last chunks even out
/// items of uneven cost (a thread idles for at most about 1/32 of its share), few enough that handing
/// them out (one atomic increment each) costs nothing next to the items.
inline constexpr std::size_t kChunksPerThread = 32;

namespace detail {

/// The lowest failing chunk of a parallel loop and its exception; safe to use from every thread.
class LowestFailure {
 public:
  explicit LowestFailure(std::size_t none) : begin_(none) {}
  /// The first index of the lowest failing chunk so far (`none` while nothing failed).
  std::size_t begin() const { return begin_.load(); }
  void record(std::size_t begin, std::exception_ptr error) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (begin < begin_.load()) {
      begin_.store(begin);
      error_ = std::move(error);
    }
  }
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::atomic<std::size_t> begin_;
  std::mutex mutex_;
  std::exception_ptr error_;
};

/// parallel_for_chunks() with an optional progress reporter (nullptr: none).
template <class Body>
void parallel_for_chunks(std::size_t count, std::size_t chunk, int threads, const Body& body,
                         ProgressReporter* progress) {
  if (chunk == 0) throw std::invalid_argument("parallel_for_chunks: chunk must be >= 1");
  std::atomic<std::size_t> next{0};
  LowestFailure failure(count);
  // Chunks are taken in increasing order, so every chunk below a failing one has been taken and runs
  // to its end (or fails lower); chunks above the lowest failure are skipped.
  auto run_chunks = [&] {
    for (;;) {
      const std::size_t begin = next.fetch_add(chunk);
      if (begin >= count || begin > failure.begin()) return;
      try {
        body(begin, std::min(count, begin + chunk));
      } catch (...) {
        failure.record(begin, std::current_exception());
      }
    }
  };
  std::vector<std::thread> workers;
  workers.reserve(static_cast<std::size_t>(threads));
  // The workers wait for `start`, so a failed start leaves no chunk half done.
  std::promise<bool> start;
  const std::shared_future<bool> started = start.get_future().share();
  std::mutex finished_mutex;
  std::condition_variable finished;
  int running = threads - 1;  // workers that have not ended (guarded by finished_mutex)
  auto run_when_started = [&] {
    if (started.get()) run_chunks();
    const std::lock_guard<std::mutex> lock(finished_mutex);
    --running;
    finished.notify_one();
  };
  for (int k = 1; k < threads; ++k) {
    try {
      workers.emplace_back(run_when_started);
    } catch (const std::system_error& e) {
      start.set_value(false);
      for (auto& worker : workers) worker.join();
      throw std::runtime_error("cannot start thread " + std::to_string(k + 1) + " of " +
                               std::to_string(threads) + " (" + e.what() + "); use fewer threads");
    }
  }
  start.set_value(true);
  run_chunks();
  if (progress != nullptr && progress->active()) {
    // The caller keeps reporting (and noticing a cancellation) until the last worker is done.
    std::unique_lock<std::mutex> lock(finished_mutex);
    while (!finished.wait_for(lock, progress->interval(), [&] { return running == 0; })) {
      lock.unlock();
      progress->poll();
      lock.lock();
    }
  }
  for (auto& worker : workers) worker.join();
  if (progress != nullptr) progress->rethrow();
  failure.rethrow();
  if (progress != nullptr) progress->finish();
}

/// The chunk size parallel_for() uses for `count` items on `threads` threads.
inline std::size_t default_chunk(std::size_t count, int threads) {
  return std::max<std::size_t>(1, count / (static_cast<std::size_t>(threads) * kChunksPerThread));
}

/// parallel_for() as a chunked loop.
template <class Body>
void parallel_for(std::size_t count, int threads, const Body& body, ProgressReporter* progress) {
  parallel_for_chunks(
      count, default_chunk(count, threads), threads,
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) body(i);
      },
      progress);
}

}  // namespace detail

/// Calls body(begin, end) for consecutive chunks [begin, end) of `chunk` indices (the last one may be
/// shorter) covering [0, count), on `threads` threads (the calling thread is one of them), chunks
/// handed out in increasing order. A body that throws should do so for its lowest failing index: that
/// exception is the one rethrown when several chunks fail. Throws std::runtime_error, after joining
/// the threads already started and before any chunk runs, when a thread cannot be started.
template <class Body>
void parallel_for_chunks(std::size_t count, std::size_t chunk, int threads, const Body& body) {
  detail::parallel_for_chunks(count, chunk, threads, body, nullptr);
}

/// parallel_for_chunks() whose body counts its items with progress.advance() (progress.hpp): the
/// calling thread reports while it runs chunks and then, once per interval, until the last worker has
/// ended. When the callback throws, the workers stop at their next advance() and its exception is
/// rethrown (before any exception of a chunk); otherwise the final report (total, total) is made after
/// the chunks' exceptions, if any, are rethrown.
template <class Body>
void parallel_for_chunks(std::size_t count, std::size_t chunk, int threads, const Body& body,
                         ProgressReporter& progress) {
  detail::parallel_for_chunks(count, chunk, threads, body, &progress);
}

/// Calls body(i) for every i in [0, count) on `threads` threads (the calling thread is one of them),
/// in chunks of about count / (32 threads) consecutive indices. Throws std::runtime_error, after
/// joining the threads already started and before any index runs, when a thread cannot be started.
template <class Body>
void parallel_for(std::size_t count, int threads, const Body& body) {
  detail::parallel_for(count, threads, body, nullptr);
}

/// parallel_for() whose body counts its items with progress.advance(), as parallel_for_chunks() does.
template <class Body>
void parallel_for(std::size_t count, int threads, const Body& body, ProgressReporter& progress) {
  detail::parallel_for(count, threads, body, &progress);
}

}  // namespace liftdyn::numerics
