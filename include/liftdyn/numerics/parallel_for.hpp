#pragma once
/// \file parallel_for.hpp
/// A deterministic parallel loop over an index range for sweeps, grids and searches.
/// [0, count) is split into `threads` contiguous blocks of (almost) equal size; block k runs on its
/// own std::thread and writes only the results of its own indices, so the output does not depend on
/// the number of threads or on scheduling. Exceptions are rethrown after every block has joined: the
/// one of the lowest block, so the error a caller sees does not depend on timing either.

#include <algorithm>
#include <cstddef>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace liftdyn::numerics {

/// Threads to use for `count` items: `requested` (0 means std::thread::hardware_concurrency()),
/// at least 1 and at most count. Throws std::invalid_argument for requested < 0.
inline int resolve_threads(int requested, std::size_t count, const char* caller) {
  if (requested < 0) {
    throw std::invalid_argument(std::string(caller) + ": threads must be >= 0 (0 = all cores), got " +
                                std::to_string(requested));
  }
  int threads =
      requested == 0 ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) : requested;
  threads = static_cast<int>(
      std::min<std::size_t>(static_cast<std::size_t>(threads), std::max<std::size_t>(1, count)));
  return threads;
}

/// Calls body(i) for every i in [0, count), block k = [k count / threads, (k + 1) count / threads) on
/// thread k (the calling thread runs block 0).
template <class Body>
void parallel_for(std::size_t count, int threads, const Body& body) {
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
  for (int k = 1; k < threads; ++k)
    workers.emplace_back(run_block, k, std::ref(errors[static_cast<std::size_t>(k)]));
  run_block(0, errors[0]);
  for (auto& worker : workers) worker.join();
  for (const auto& error : errors) {
    if (error) std::rethrow_exception(error);
  }
}

}  // namespace liftdyn::numerics
