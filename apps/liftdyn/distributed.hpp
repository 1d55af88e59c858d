#pragma once
/// \file distributed.hpp
/// The program's MPI layer (built when CMake finds MPI; without it one process is the whole world).
/// MPI is initialised only when the program was started by mpirun (Open MPI's OMPI_COMM_WORLD_SIZE or
/// PMIx's PMIX_RANK in the environment), so a plain run never touches MPI. Work units (chunks, blocks,
/// rows) are split into contiguous rank ranges; rank 0 gathers, prints, and the other ranks print
/// nothing (output.hpp's emit() and main's error line are silent there).

#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>
#include <vector>

namespace liftdyn::cli {

/// Initialises MPI when launched by mpirun; finalises it on destruction.
class DistributedSession {
 public:
  DistributedSession(int& argc, char**& argv);
  ~DistributedSession();
  DistributedSession(const DistributedSession&) = delete;
  DistributedSession& operator=(const DistributedSession&) = delete;
};

int process_rank();   ///< 0 without MPI.
int process_count();  ///< 1 without MPI.
inline bool is_root_process() { return process_rank() == 0; }

/// This rank's units of [0, count): [rank count / size, (rank + 1) count / size).
std::pair<std::uint64_t, std::uint64_t> rank_range(std::uint64_t count);

/// Every rank's bytes concatenated in rank order, on rank 0 (empty elsewhere). One MPI_Gatherv.
std::vector<char> gather_bytes(const std::vector<char>& mine);
/// Element-wise sum over the ranks, on rank 0 (empty elsewhere). One MPI_Reduce.
std::vector<std::uint64_t> sum_counts(const std::vector<std::uint64_t>& mine);

/// gather_bytes() of trivially copyable values.
template <class T>
std::vector<T> gather_values(const std::vector<T>& mine) {
  static_assert(std::is_trivially_copyable_v<T>);
  std::vector<char> bytes(mine.size() * sizeof(T));
  if (!mine.empty()) std::memcpy(bytes.data(), mine.data(), bytes.size());
  const std::vector<char> all = gather_bytes(bytes);
  std::vector<T> values(all.size() / sizeof(T));
  if (!values.empty()) std::memcpy(values.data(), all.data(), values.size() * sizeof(T));
  return values;
}

}  // namespace liftdyn::cli
