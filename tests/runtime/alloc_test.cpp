// The real-time path allocates nothing: operator new/delete (and, outside sanitizer builds,
// malloc/calloc/realloc) are replaced here by counting versions, and the count is taken on the
// loop thread only while whole scenarios run: every solver, scripted and noisy channels, replay,
// the drive controller, and the threaded logger in real-time mode.
#include <gtest/gtest.h>

// These are replacements of the global allocation functions: free() on memory from our own
// operator new (which calls malloc) is correct, whatever GCC infers after inlining.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <new>

#include "runtime/scenario/simulation.h"
#include "support.h"

namespace {

thread_local bool t_counting = false;
std::atomic<long> g_allocations{0};

void note() noexcept {
  if (t_counting) g_allocations.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

void* operator new(std::size_t n) {
  note();
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  note();
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void* operator new(std::size_t n, std::align_val_t a) {
  note();
  void* p = nullptr;
  if (posix_memalign(&p, std::max(sizeof(void*), static_cast<std::size_t>(a)), n == 0 ? 1 : n) != 0) {
    throw std::bad_alloc();
  }
  return p;
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kCountsMalloc = false;  // ASan owns malloc; operator new is still counted
#else
constexpr bool kCountsMalloc = true;
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
  note();
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}
}
#endif

namespace vmsim {
namespace {

namespace fs = std::filesystem;

// Builds the scenario, starts its tasks, then counts allocations on this thread during the loop.
long allocations_in_loop(const std::string& file, RunMode mode, double duration_s) {
  ScenarioOverrides ov;
  ov.mode = mode;
  ov.duration_s = duration_s;
  ov.out_dir = test::temp_dir("alloc_out").string();
  auto sim = Simulation::load(file, default_registry(), ov);
  Scheduler& s = sim->scheduler();
  for (int i = 0; i < s.size(); ++i) s.task(i).start();
  VirtualClock vclock;
  MonotonicClock mono;
  Clock& clock = mode == RunMode::kRealtime ? static_cast<Clock&>(vclock) : static_cast<Clock&>(mono);
  Loop loop(s, clock);
  const auto ticks = static_cast<std::uint64_t>(duration_s * s.base_rate_hz());
  loop.request_snapshot();  // the on-demand statistics copy is part of the path
  g_allocations = 0;
  t_counting = true;
  const RunOutcome o =
      mode == RunMode::kRealtime ? loop.run_realtime(ticks, RealtimeOptions{}) : loop.run_sil(ticks);
  t_counting = false;
  const long n = g_allocations.load();
  EXPECT_EQ(o.reason, StopReason::kCompleted);
  EXPECT_EQ(o.ticks, ticks);
  s.finish();
  return n;
}

TEST(RealTimePath, CountingWorks) {
  std::printf("counting operator new%s\n",
              kCountsMalloc ? " and malloc/calloc/realloc" : " (ASan build: malloc is ASan's)");
  g_allocations = 0;
  t_counting = true;
  auto* p = new std::vector<int>(100);
  t_counting = false;
  delete p;
  EXPECT_GE(g_allocations.load(), 2) << "the counter must see allocations, or the tests below prove nothing";
}

std::string every_feature_scenario(const fs::path& dir, const std::string& solver) {
  test::write_file(dir / "rec.csv", "t [s],operator.brake [1]\n0,0\n0.5,0.2\n1,0\n");
  return test::write_file(dir / ("s_" + solver + ".yaml"),
                          "scenario: alloc\nduration_s: 1\n"
                          "model: {name: vehicle, solver: " +
                              solver +
                              "}\n"
                              "operator:\n  sources: {rec: {kind: replay, file: rec.csv}}\n"
                              "  channels:\n"
                              "    steering_wheel_angle_rad: {script: [[0, 0], [1, 0.5]], noise_std: 0.01}\n"
                              "    throttle: {script: [[0, 0.2], [0.5, 0.4]], interpolate: hold}\n"
                              "    brake: {source: rec}\n"
                              "references: {speed_mps: {script: [[0, 0], [1, 2]], unit: m/s}}\n"
                              "controller: {drive: {mode: speed}}\n"
                              "outputs: {logs: [{file: log.csv, signals: \"*\", decimation: 4}]}\n");
}

// A task that allocates in step(): the negative control, so a zero below means something.
class Allocating final : public Task {
 public:
  std::string_view name() const noexcept override { return "allocating"; }
  void connect(const SignalBus&) override {}
  void step(TaskIo&) noexcept override { v_.push_back(1.0); }

 private:
  std::vector<double> v_;
};

TEST(RealTimePath, TheCounterCatchesAnAllocatingTaskInTheLoop) {
  Scheduler s;
  s.add(std::make_unique<Allocating>(), TaskSpec{});
  s.connect();
  VirtualClock clock;
  Loop loop(s, clock);
  g_allocations = 0;
  t_counting = true;
  loop.run_realtime(100, RealtimeOptions{});
  t_counting = false;
  EXPECT_GT(g_allocations.load(), 0);
}

TEST(RealTimePath, NoAllocationInTheLoopForAnySolverInSilAndRealTime) {
  const auto dir = test::temp_dir("alloc");
  for (const std::string solver : {"euler", "heun", "rk3", "rk4", "dopri5", "rosenbrock", "baked"}) {
    const std::string f = every_feature_scenario(dir, solver);
    EXPECT_EQ(allocations_in_loop(f, RunMode::kSil, 0.25), 0) << solver << " in SIL";
    EXPECT_EQ(allocations_in_loop(f, RunMode::kRealtime, 0.25), 0) << solver << " in real time";
  }
}

TEST(RealTimePath, NoAllocationInTheDemoScenarios) {
  EXPECT_EQ(allocations_in_loop(test::scenario_path("vehicle_demo.yaml"), RunMode::kRealtime, 2.0), 0);
  // the coupled plant with the discrete arm controller, wired by name
  EXPECT_EQ(allocations_in_loop(test::scenario_path("plant_demo.yaml"), RunMode::kRealtime, 0.5), 0);
}

}  // namespace
}  // namespace vmsim
