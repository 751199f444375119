// Validating a scenario grows linearly with its size. Wall-clock time is too noisy on a shared
// machine to assert, so the work is counted deterministically: the steps of the name lookups that
// building makes (runtime/core/work_count.h: signal names on the bus, keys of configuration maps,
// the columns of a log) and the heap allocations of the loading thread. A scenario with N and 4N
// references must cost about 4 times as much; work that grows with the square of the size (a
// lookup that scans every signal, once per signal) costs 16 times as much.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "runtime/blocks/builtin.h"
#include "runtime/core/work_count.h"
#include "runtime/scenario/simulation.h"
#include "support.h"
#include "tests/support/alloc_counter.h"

namespace vmsim {
namespace {

namespace fs = std::filesystem;

// vehicle_demo.yaml with `n` more constant references (each also a bus signal and, through the
// log's `ref.*`, a log column).
std::string with_references(const fs::path& dir, int n) {
  std::string text = test::slurp(test::scenario_path("vehicle_demo.yaml"));
  const std::string key = "\nreferences:\n";
  const size_t at = text.find(key);
  if (at == std::string::npos) {
    ADD_FAILURE() << "vehicle_demo.yaml has no references block to extend";
    return {};
  }
  std::string refs;
  for (int i = 0; i < n; ++i) refs += "  r" + std::to_string(i) + "_mps: " + std::to_string(i % 7) + ".5\n";
  text.insert(at + key.size(), refs);
  return test::write_file(dir / ("refs_" + std::to_string(n) + ".yaml"), text);
}

struct Work {
  std::uint64_t lookup_steps = 0;
  long allocations = 0;
};

Work load_work(const std::string& file, const fs::path& out) {
  ScenarioOverrides ov;
  ov.out_dir = out.string();
  const std::uint64_t before = lookup_steps();
  test::Counting counting;
  auto sim = Simulation::load(file, default_registry(), ov);  // what `vmsim validate` does
  counting.stop();
  Work w{lookup_steps() - before, counting.allocations()};
  EXPECT_GT(sim->scheduler().size(), 0);
  return w;
}

TEST(ValidationScaling, LoadingWorkGrowsLinearlyWithTheNumberOfReferences) {
  const auto dir = test::temp_dir("scaling");
  constexpr int kN = 2500;
  const std::string small = with_references(dir, kN);
  const std::string large = with_references(dir, 4 * kN);
  const Work a = load_work(small, dir / "out");
  const Work b = load_work(large, dir / "out");
  const double steps = static_cast<double>(b.lookup_steps) / static_cast<double>(a.lookup_steps);
  const double allocs = static_cast<double>(b.allocations) / static_cast<double>(a.allocations);
  std::printf("N = %d: %llu lookup steps, %ld allocations; 4N: %llu, %ld (x%.2f, x%.2f)\n", kN,
              static_cast<unsigned long long>(a.lookup_steps), a.allocations,
              static_cast<unsigned long long>(b.lookup_steps), b.allocations, steps, allocs);
  ASSERT_GT(a.lookup_steps, static_cast<std::uint64_t>(kN)) << "the counter must see the lookups";
  // Linear work is 4x plus the scenario's fixed part (below 4x); N log N would be at most 4.7x;
  // quadratic 16x. 4.5 leaves room for the fixed part and the sets' logarithms.
  EXPECT_LT(steps, 4.5) << "name lookups grow faster than the scenario";
  if (test::counts_malloc() || a.allocations > 0) {
    EXPECT_GT(a.allocations, kN) << "the counter must see the loading's allocations";
    EXPECT_LT(allocs, 4.5) << "allocations grow faster than the scenario";
  }
}

}  // namespace
}  // namespace vmsim
