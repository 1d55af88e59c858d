#pragma once
/// \file parallel_for.hpp
/// A deterministic parallel loop over an index range for sweeps, grids and searches.
/// [0, count) is split into `threads` contiguous blocks of (almost) equal size; block k runs on its
/// own std::thread and writes only the results of its own indices, so the output does not depend on
/// the number of threads or on scheduling. Exceptions are rethrown after every block has joined: the
/// one of the lowest block, so the error a caller sees does not depend on timing either. A thread the
/// system cannot start (address space or process limits) is an error, not an abort: the threads already
/// started are joined and std::runtime_error says how many started.

#include <algorithm>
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

namespace detail {

/// parallel_for() with an optional progress reporter (nullptr: none).
template <class Body>
void parallel_for(std::size_t count, int threads, const Body& body, ProgressReporter* progress) {
  auto run_block = [&](int k, std::exception_ptr& error) {
    const std::size_t begin = count * static_cast<std::size_t>(k) / static_cast<std::size_t>(threads);
    const std::size_t end = count * static_cast<std::size_t>(k + 1) / static_cast<std::size_t>(threads);
    try {
      for (std::size_t i = begin; i < end; ++i) body(i);
    } catch (...) {
      error = std::current_exception();
    }
  };
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threads));
  std::vector<std::thread> workers;
  workers.reserve(static_cast<std::size_t>(threads));
  // The workers wait for `start`, so a failed start leaves no block half done.
  std::promise<bool> start;
  const std::shared_future<bool> started = start.get_future().share();
  std::mutex finished_mutex;
  std::condition_variable finished;
  int running = threads - 1;  // workers whose block has not ended (guarded by finished_mutex)
  auto run_when_started = [&](int k, std::exception_ptr& error) {
    if (started.get()) run_block(k, error);
    const std::lock_guard<std::mutex> lock(finished_mutex);
    --running;
    finished.notify_one();
  };
  for (int k = 1; k < threads; ++k) {
    try {
      workers.emplace_back(run_when_started, k, std::ref(errors[static_cast<std::size_t>(k)]));
    } catch (const std::system_error& e) {
      start.set_value(false);
      for (auto& worker : workers) worker.join();
      throw std::runtime_error("cannot start thread " + std::to_string(k + 1) + " of " +
                               std::to_string(threads) + " (" + e.what() + "); use fewer threads");
    }
  }
  start.set_value(true);
  run_block(0, errors[0]);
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
  for (const auto& error : errors) {
    if (error) std::rethrow_exception(error);
  }
  if (progress != nullptr) progress->finish();
}

}  // namespace detail

/// Calls body(i) for every i in [0, count), block k = [k count / threads, (k + 1) count / threads) on
/// thread k (the calling thread runs block 0). Throws std::runtime_error, after joining the threads
/// already started and before any block runs, when a thread cannot be started.
template <class Body>
void parallel_for(std::size_t count, int threads, const Body& body) {
  detail::parallel_for(count, threads, body, nullptr);
}

/// parallel_for() whose body counts its items with progress.advance() (progress.hpp). The calling
/// thread reports while it runs block 0 and then, once per interval, until the last block has ended.
/// When the callback throws, the workers stop at their next advance() and its exception is rethrown
/// (before any exception of a block); otherwise the final report (total, total) is made after the
/// blocks' exceptions, if any, are rethrown.
template <class Body>
void parallel_for(std::size_t count, int threads, const Body& body, ProgressReporter& progress) {
  detail::parallel_for(count, threads, body, &progress);
}

}  // namespace liftdyn::numerics
