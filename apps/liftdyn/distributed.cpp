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

std::vector<double> all_gather_numbers(const std::vector<double>& mine) {
  if (!g_active || g_size == 1) return mine;
  if (mine.size() > static_cast<std::size_t>(INT32_MAX))
    throw std::length_error("all-gather: more than 2^31 numbers per rank");
  const int count = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(g_size)), offsets(static_cast<std::size_t>(g_size));
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::size_t total = 0;
  for (int r = 0; r < g_size; ++r) {
    if (total > static_cast<std::size_t>(INT32_MAX))
      throw std::length_error("all-gather: more than 2^31 numbers");
    offsets[static_cast<std::size_t>(r)] = static_cast<int>(total);
    total += static_cast<std::size_t>(counts[static_cast<std::size_t>(r)]);
  }
  std::vector<double> all(total);
  MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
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
std::vector<double> all_gather_numbers(const std::vector<double>& mine) { return mine; }

#endif

int process_rank() { return g_rank; }
int process_count() { return g_size; }

std::pair<std::uint64_t, std::uint64_t> rank_range(std::uint64_t count) {
  const auto r = static_cast<std::uint64_t>(g_rank), n = static_cast<std::uint64_t>(g_size);
  return {count * r / n, count * (r + 1) / n};
}

namespace {

template <class V>
void append(std::vector<char>& out, const V& value) {
  static_assert(std::is_trivially_copyable_v<V>);
  const char* bytes = reinterpret_cast<const char*>(&value);
  out.insert(out.end(), bytes, bytes + sizeof value);
}

}  // namespace

// The tags are the alternatives' indices: monostate, double, int64, Flag, string.
static_assert(std::variant_size_v<FieldValue> == 5 &&
              std::is_same_v<std::variant_alternative_t<4, FieldValue>, std::string>);

void pack_field_values(const std::vector<FieldValue>& values, std::vector<char>& out) {
  for (const FieldValue& value : values) {
    out.push_back(static_cast<char>(value.index()));
    if (const auto* x = std::get_if<double>(&value)) append(out, *x);
    if (const auto* n = std::get_if<std::int64_t>(&value)) append(out, *n);
    if (const auto* f = std::get_if<Flag>(&value)) out.push_back(static_cast<char>(*f ? (**f ? 1 : 0) : 2));
    if (const auto* t = std::get_if<std::string>(&value)) {
      append(out, static_cast<std::uint64_t>(t->size()));
      out.insert(out.end(), t->begin(), t->end());
    }
  }
}

std::vector<std::vector<FieldValue>> unpack_field_rows(const std::vector<char>& bytes, std::size_t fields) {
  std::size_t at = 0;
  auto take = [&](std::size_t count) {
    if (bytes.size() - at < count) throw std::logic_error("unpack_field_rows: truncated bytes");
    const char* from = bytes.data() + at;
    at += count;
    return from;
  };
  auto read = [&](auto& value) { std::memcpy(&value, take(sizeof value), sizeof value); };
  std::vector<std::vector<FieldValue>> rows;
  while (at < bytes.size()) {
    std::vector<FieldValue> row;
    for (std::size_t k = 0; k < fields; ++k) {
      const auto tag = static_cast<std::size_t>(*take(1));
      if (tag == 0) {
        row.emplace_back(std::monostate{});
      } else if (tag == 1) {
        double x = 0.0;
        read(x);
        row.emplace_back(x);
      } else if (tag == 2) {
        std::int64_t n = 0;
        read(n);
        row.emplace_back(n);
      } else if (tag == 3) {
        const char f = *take(1);
        row.emplace_back(f == 2 ? Flag() : Flag(f == 1));
      } else if (tag == 4) {
        std::uint64_t length = 0;
        read(length);
        row.emplace_back(std::string(take(length), length));
      } else {
        throw std::logic_error("unpack_field_rows: unknown tag");
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace liftdyn::cli
