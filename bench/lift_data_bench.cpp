// Reading a lifts file of 10 000 to 1 000 000 rows (the seven bundled rows repeated under new names)
// from memory. Linear parsing shows as a constant time per row (the "per_row" counter and the
// fitted complexity); the memory kept is the table, reported as "kept_bytes_per_row" from the growth
// of the peak resident set.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "liftdyn/io/lift_data.hpp"

namespace {

/// The bundled file with its data rows repeated to `rows` rows, each named uniquely.
const std::string& lifts_text(long rows) {
  static std::map<long, std::string> cache;
  std::string& text = cache[rows];
  if (!text.empty()) return text;
  std::ifstream in(std::string(LIFTDYN_DATA_DIR) + "/ship_lifts.csv");
  std::string line, header;
  std::vector<std::string> data;  // each row without its name
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header.empty()) {
      header = line;
    } else {
      data.push_back(line.substr(line.find(',')));
    }
  }
  text = header + "\n";
  for (long r = 0; r < rows; ++r) text += "Lift" + std::to_string(r) + data[r % data.size()] + "\n";
  return text;
}

long peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss * 1024L;
}

void BM_ParseLiftTable(benchmark::State& state) {
  const long rows = state.range(0);
  const std::string& text = lifts_text(rows);
  const long rss_before = peak_rss_bytes();
  for (auto _ : state) {
    std::istringstream in(text);
    const liftdyn::LiftTable table = liftdyn::parse_lift_table(in, "bench.csv");
    if (static_cast<long>(table.lifts.size()) != rows) state.SkipWithError("wrong row count");
    benchmark::DoNotOptimize(table.lifts.data());
  }
  state.SetComplexityN(rows);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.counters["per_row"] = benchmark::Counter(
      static_cast<double>(rows), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["kept_bytes_per_row"] =
      static_cast<double>(peak_rss_bytes() - rss_before) / static_cast<double>(rows);
}
BENCHMARK(BM_ParseLiftTable)
    ->RangeMultiplier(10)
    ->Range(10'000, 1'000'000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

}  // namespace
BENCHMARK_MAIN();
