#include "distributed.hpp"

#include <cstdlib>
#include <stdexcept>

#ifdef LIFTDYN_WITH_MPI
#include <mpi.h>
#endif

namespace liftdyn::cli {
namespace {

bool g_active = false;
int g_rank = 0;
int g_size = 1;

}  // namespace

#ifdef LIFTDYN_WITH_MPI

DistributedSession::DistributedSession(int& argc, char**& argv) {
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMIX_RANK")) return;
  MPI_Init(&argc, &argv);
  g_active = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
}

DistributedSession::~DistributedSession() {
  if (g_active) MPI_Finalize();
}

std::vector<char> gather_bytes(const std::vector<char>& mine) {
  if (!g_active || g_size == 1) return mine;
  const int count = static_cast<int>(mine.size());
  if (mine.size() > static_cast<std::size_t>(INT32_MAX))
    throw std::length_error("gather: more than 2 GB per rank");
  std::vector<int> counts(static_cast<std::size_t>(g_size)), offsets(static_cast<std::size_t>(g_size));
  // Two calls of one collective pattern: sizes, then the bytes.
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<char> all;
  if (g_rank == 0) {
    std::size_t total = 0;
    for (int r = 0; r < g_size; ++r) {
      offsets[static_cast<std::size_t>(r)] = static_cast<int>(total);
      total += static_cast<std::size_t>(counts[static_cast<std::size_t>(r)]);
    }
    all.resize(total);
  }
  MPI_Gatherv(mine.data(), count, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE, 0,
              MPI_COMM_WORLD);
  return all;
}

std::vector<std::uint64_t> sum_counts(const std::vector<std::uint64_t>& mine) {
  if (!g_active || g_size == 1) return mine;
  std::vector<std::uint64_t> total(g_rank == 0 ? mine.size() : 0);
  MPI_Reduce(mine.data(), total.data(), static_cast<int>(mine.size()), MPI_UINT64_T, MPI_SUM, 0,
             MPI_COMM_WORLD);
  return total;
}

#else

DistributedSession::DistributedSession(int&, char**&) {}
DistributedSession::~DistributedSession() = default;
std::vector<char> gather_bytes(const std::vector<char>& mine) { return mine; }
std::vector<std::uint64_t> sum_counts(const std::vector<std::uint64_t>& mine) { return mine; }

#endif

int process_rank() { return g_rank; }
int process_count() { return g_size; }

std::pair<std::uint64_t, std::uint64_t> rank_range(std::uint64_t count) {
  const auto r = static_cast<std::uint64_t>(g_rank), n = static_cast<std::uint64_t>(g_size);
  return {count * r / n, count * (r + 1) / n};
}

}  // namespace liftdyn::cli
