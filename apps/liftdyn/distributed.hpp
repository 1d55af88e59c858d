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

#include "liftdyn/field_table.hpp"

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
/// Every rank's numbers concatenated in rank order, on every rank. One MPI_Allgather of the counts,
/// one MPI_Allgatherv.
std::vector<double> all_gather_numbers(const std::vector<double>& mine);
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

/// Rows of field values (field_table.hpp) as bytes, a value a tag byte (its alternative) and its payload
/// (8 bytes of a number or count, 1 of a flag, a length and the bytes of a text), and back; the values,
/// texts included, come back bit for bit.
void pack_field_values(const std::vector<FieldValue>& values, std::vector<char>& out);
/// The rows of pack_field_values(), `fields` values each; throws std::logic_error for bytes it did not
/// write (a programming error).
std::vector<std::vector<FieldValue>> unpack_field_rows(const std::vector<char>& bytes, std::size_t fields);

/// The field values of every rank's results (field_table<T>()), in rank order, on rank 0 (empty
/// elsewhere): the MPI gather of rows of any self-describing result.
template <class T>
std::vector<std::vector<FieldValue>> gather_field_rows(const std::vector<T>& mine) {
  std::vector<char> bytes;
  for (const T& result : mine) pack_field_values(field_values(result), bytes);
  return unpack_field_rows(gather_bytes(bytes), field_table<T>().size());
}

}  // namespace liftdyn::cli
