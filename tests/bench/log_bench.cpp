// A CSV log row in direct writing (SIL), with and without the flush interval's clock read: what
// the time-bounded flush costs per row. Rows of 41 and 112 columns (vehicle_demo's log and every
// signal of vehicle_demo), into a file in /tmp.
//   log_bench [--benchmark_repetitions=5 ...]
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "runtime/log/csv_log.h"
#include "runtime/sched/clock.h"

namespace {

struct Log {
  explicit Log(int columns) : values(static_cast<size_t>(columns)) {
    std::vector<vmsim::CsvLog::Column> cols;
    for (int i = 0; i < columns; ++i) cols.push_back({"signal_" + std::to_string(i), "m"});
    for (int i = 0; i < columns; ++i) values[static_cast<size_t>(i)] = 1.0 / (i + 3.0) + 1e3 * i;
    log.open("/tmp/vmsim_log_bench_" + std::to_string(::getpid()) + ".csv", cols);
  }
  ~Log() {
    log.flush();
    ::unlink((log.path() + ".part").c_str());
  }
  vmsim::CsvLog log;
  std::vector<double> values;
};

// The row alone: the write path as it was without the flush interval.
void BM_CsvRow(benchmark::State& state) {
  Log l(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    l.values[0] += 5e-4;
    l.log.write_row(l.values);
  }
  state.SetItemsProcessed(state.iterations());
}

// The row and the flush interval's check, as LogTask::step does it: a coarse clock read per row.
void BM_CsvRowFlushIfDue(benchmark::State& state) {
  Log l(static_cast<int>(state.range(0)));
  vmsim::CoarseMonotonicClock clock;
  for (auto _ : state) {
    l.values[0] += 5e-4;
    l.log.write_row(l.values);
    l.log.flush_if_due(clock.now_ns());
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_CoarseClock(benchmark::State& state) {
  vmsim::CoarseMonotonicClock clock;
  for (auto _ : state) benchmark::DoNotOptimize(clock.now_ns());
}

void BM_MonotonicClock(benchmark::State& state) {
  vmsim::MonotonicClock clock;
  for (auto _ : state) benchmark::DoNotOptimize(clock.now_ns());
}

}  // namespace

BENCHMARK(BM_CsvRow)->Arg(41)->Arg(112);
BENCHMARK(BM_CsvRowFlushIfDue)->Arg(41)->Arg(112);
BENCHMARK(BM_CoarseClock);
BENCHMARK(BM_MonotonicClock);
BENCHMARK_MAIN();
