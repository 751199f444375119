// The real-time path allocates nothing: the allocation counter (tests/support/alloc_counter.h)
// counts on the loop thread only, while whole scenarios run: every solver, scripted and noisy
// channels, replay, the drive controller, CSV and MAT logs written from the loop (SIL), the
// threaded logger in real-time mode, and FMUs as tasks (the hand-written test FMUs of tests/fmi:
// Model Exchange with state and time events, Co-Simulation with every variable type).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "runtime/blocks/builtin.h"
#include "runtime/cli/library_kinds.h"
#include "runtime/scenario/simulation.h"
#include "support.h"
#include "tests/support/alloc_counter.h"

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
  test::Counting counting;
  const RunOutcome o =
      mode == RunMode::kRealtime ? loop.run_realtime(ticks, RealtimeOptions{}) : loop.run_sil(ticks);
  counting.stop();
  const long n = counting.allocations();
  EXPECT_EQ(o.reason, StopReason::kCompleted);
  EXPECT_EQ(o.ticks, ticks);
  s.finish();
  return n;
}

TEST(RealTimePath, CountingWorks) {
  std::printf("counting operator new%s\n", test::counts_malloc()
                                               ? " and malloc/calloc/realloc"
                                               : " (sanitizer build: malloc is the sanitizer's)");
  test::Counting counting;
  auto* p = new std::vector<int>(100);
  test::keep(p);
  counting.stop();
  delete p;
  EXPECT_GE(counting.allocations(), 2)
      << "the counter must see allocations, or the tests below prove nothing";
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
                              "outputs: {logs: [{file: log.csv, signals: \"*\", decimation: 4},\n"
                              "                 {file: log.mat, signals: \"*\", decimation: 4}]}\n");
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
  test::Counting counting;
  loop.run_realtime(100, RealtimeOptions{});
  counting.stop();
  EXPECT_GT(counting.allocations(), 0);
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

// VMSIM_TEST_FMU_DIR: the folder of the test FMUs (tests/fmi/CMakeLists.txt defines it here).
TEST(RealTimePath, NoAllocationInTheLoopWithFmuTasks) {
  static const bool registered = [] {  // kind: fmu, as the vmsim command has it
    register_library_kinds(default_registry());
    return true;
  }();
  ASSERT_TRUE(registered);
  const auto dir = test::temp_dir("alloc_fmu");
  const std::string fmus = VMSIM_TEST_FMU_DIR;
  const std::string f = test::write_file(
      dir / "fmus.yaml",
      "scenario: alloc_fmu\nduration_s: 1\nbase_rate_hz: 1000\ntasks:\n"
      "  - {kind: fmu, file: " +
          fmus +
          "/bouncing_ball.fmu, name: ball, solver: rk4, rate: 1000}\n"
          "  - {kind: fmu, file: " +
          fmus +
          "/bouncing_ball3.fmu, name: ball3, solver: rosenbrock, rate: 500}\n"
          "  - {kind: fmu, file: " +
          fmus +
          "/van_der_pol3.fmu, name: vdp, solver: dopri5, rate: 100}\n"
          "  - {kind: fmu, file: " +
          fmus +
          "/stair3.fmu, name: stair, rate: {period_s: 0.003}}\n"
          "  - {kind: fmu, file: " +
          fmus +
          "/feedthrough.fmu, name: ft, params: {label: hello},\n"
          "     inputs: {real_in: ball.h, int_in: 2.6, bool_in: ball.v, enum_in: 2}}\n"
          "  - {kind: fmu, file: " +
          fmus +
          "/feedthrough3.fmu, name: ft3, params: {blob: beef},\n"
          "     inputs: {Float64_in: ft.real_gain_out, Int64_in: {signal: ft.int_out, gain: 2}}}\n"
          "outputs: {logs: [{file: log.csv, signals: \"*\"}]}\n");
  EXPECT_EQ(allocations_in_loop(f, RunMode::kSil, 3.0), 0) << "in SIL";
  EXPECT_EQ(allocations_in_loop(f, RunMode::kRealtime, 1.0), 0) << "in real time";
}

}  // namespace
}  // namespace vmsim
