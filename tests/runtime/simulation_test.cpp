// Whole scenarios in-process: bit-identical SIL logs, seeds, the non-finite guard flushing the
// logs, replay of a recorded operator log, stop requests and real time on a virtual clock.
#include "runtime/scenario/simulation.h"
#include "runtime/blocks/builtin.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "runtime/core/config_node.h"
#include "runtime/scenario/report.h"
#include "support.h"

namespace vmsim {
namespace {

namespace fs = std::filesystem;

RunReport run_file(const std::string& file, const fs::path& out, double duration_s,
                   std::optional<std::uint64_t> seed = std::nullopt, Clock* clock = nullptr,
                   std::optional<RunMode> mode = std::nullopt, const std::atomic<bool>* stop = nullptr) {
  ScenarioOverrides ov;
  ov.out_dir = out.string();
  ov.duration_s = duration_s;
  ov.seed = seed;
  ov.mode = mode;
  auto sim = Simulation::load(file, default_registry(), ov);
  MonotonicClock mono;
  RunControl ctl;
  ctl.report = nullptr;
  ctl.stop = stop;
  FILE* devnull = std::fopen("/dev/null", "w");
  ctl.report = devnull;
  RunReport r = sim->run(clock != nullptr ? *clock : mono, ctl);
  std::fclose(devnull);
  return r;
}

nlohmann::json summary(const fs::path& out) {
  return nlohmann::json::parse(test::slurp(out / "summary.json"));
}

// A scenario with noisy scripted operator channels, so the seed matters.
std::string noisy_scenario(const fs::path& dir) {
  return test::write_file(dir / "noisy.yaml", R"(scenario: noisy
duration_s: 3
seed: 7
model: {name: vehicle, solver: {method: rk3, substeps: 2}}
operator:
  channels:
    steering_wheel_angle_rad: {script: [[0, 0], [1, 0.5], [3, -0.5]], noise_std: 0.02}
    throttle: {constant: 0.3, noise_std: 0.05}
controller: {drive: {mode: pedals, max_drive_torque_Nm: 4000}}
outputs:
  logs:
    - {file: log.csv, signals: "*", decimation: 10}
    - {file: operator.csv, signals: [operator.*], decimation: 20}
)");
}

TEST(Simulation, SilRunsAreBitIdenticalForTheSameSeedAndDifferForAnother) {
  const auto dir = test::temp_dir("determinism");
  const std::string f = noisy_scenario(dir);
  const auto a = run_file(f, dir / "a", 3.0);
  const auto b = run_file(f, dir / "b", 3.0);
  const auto c = run_file(f, dir / "c", 3.0, 8);
  ASSERT_EQ(a.status, "completed") << a.failure;
  const std::string la = test::slurp(dir / "a" / "log.csv");
  EXPECT_GT(la.size(), 100000u);
  EXPECT_EQ(la, test::slurp(dir / "b" / "log.csv")) << "same scenario and seed must give a bit-identical log";
  EXPECT_NE(la, test::slurp(dir / "c" / "log.csv")) << "another seed must change the noisy channels";
  EXPECT_EQ(summary(dir / "a")["seed"], 7);
  EXPECT_EQ(summary(dir / "c")["seed"], 8);
}

TEST(Simulation, TheDemoScenarioMatchesTheManoeuvre) {
  const auto dir = test::temp_dir("demo");
  const auto r = run_file(test::scenario_path("vehicle_demo.yaml"), dir, 45.0);
  ASSERT_EQ(r.status, "completed") << r.failure;
  const auto j = summary(dir);
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["ticks"], 90000);
  EXPECT_EQ(j["logs"][0]["rows"], 4500);
  EXPECT_EQ(j["logs"][0]["complete"], true);
  // Per-task statistics: the plant ran every tick, the drive controller every second one.
  std::map<std::string, nlohmann::json> tasks;
  for (const auto& t : j["tasks"]) tasks[t["name"]] = t;
  EXPECT_EQ(tasks["vehicle"]["runs"], 90000);
  EXPECT_EQ(tasks["drive"]["runs"], 45000);
  EXPECT_EQ(tasks["operator"]["rate_hz"], 100.0);
  EXPECT_GT(tasks["vehicle"]["exec"]["count"], 0);
  // The last row: the truck stopped after the curve, where the manoeuvre leaves it
  // (64.26 m, 65.27 m): the scenario's controller runs at 1 kHz on held signals, the built-in one at 2 kHz.
  const std::string log = test::slurp(dir / "log.csv");
  const auto header_end = log.find('\n');
  const std::string header = log.substr(0, header_end);
  EXPECT_EQ(header.rfind("t [s],operator.steering_wheel_angle_rad [rad],", 0), 0u) << header;
  const auto last_start = log.rfind('\n', log.size() - 2) + 1;
  std::vector<double> last;
  std::stringstream ss(log.substr(last_start));
  for (std::string cell; std::getline(ss, cell, ',');) last.push_back(std::stod(cell));
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string cell; std::getline(hs, cell, ',');) names.push_back(cell);
  auto col = [&](const std::string& n) {
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == n) return last[i];
    }
    ADD_FAILURE() << "no column " << n;
    return 0.0;
  };
  EXPECT_NEAR(col("chassis_x_W_m [m]"), 64.26, 0.3);
  EXPECT_NEAR(col("chassis_y_W_m [m]"), 65.27, 0.3);
  EXPECT_NEAR(col("chassis_vx_B_mps [m/s]"), 0.0, 1e-3);
}

TEST(Simulation, NonFiniteStateStopsWithADiagnosisAndKeepsTheFlushedLog) {
  const auto dir = test::temp_dir("nonfinite");
  const std::string f = test::write_file(dir / "blow.yaml", R"(scenario: blow
duration_s: 5
base_rate_hz: 200
rates: {plant: 200, operator: 100, log: 200}
model:
  name: vehicle
  solver: euler          # explicit Euler at 5 ms: far outside its stability region
  initial_state: {z_W_m: 1.3}
  inputs: {brake_torque_fl_Nm: 4000, brake_torque_fr_Nm: 4000, drive_torque_rl_Nm: 500}
outputs: {logs: [{file: log.csv, signals: [chassis_z_W_m], decimation: 1}]}
)");
  const auto r = run_file(f, dir / "out", 5.0);
  EXPECT_EQ(r.status, "failed");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.failure.find("model 'vehicle': state "), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find(" went non-finite first: "), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("euler, 1 substep(s)); "), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("; inputs of that step:"), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("brake_torque_fl_Nm=4000"), std::string::npos) << r.failure;
  EXPECT_FALSE(fs::exists(dir / "out" / "log.csv")) << "a failed run's log must not look complete";
  const std::string part = test::slurp(dir / "out" / "log.csv.part");
  EXPECT_EQ(part.rfind("t [s],chassis_z_W_m [m]\n", 0), 0u);
  const long rows = std::count(part.begin(), part.end(), '\n') - 1;
  const auto j = summary(dir / "out");
  EXPECT_EQ(j["status"], "failed");
  EXPECT_EQ(j["logs"][0]["rows"], rows) << "every row logged before the failure is in the flushed .part";
  EXPECT_GT(rows, 5);
  EXPECT_EQ(j["logs"][0]["complete"], false);
}

TEST(Simulation, RecordedOperatorInputsReplayExactly) {
  const auto dir = test::temp_dir("replay");
  const std::string f = noisy_scenario(dir);
  const auto a = run_file(f, dir / "rec", 3.0);
  ASSERT_EQ(a.status, "completed");
  // Replay the recorded operator log (100 Hz rows = the operator rate) instead of the scripts.
  const std::string g =
      test::write_file(dir / "replay.yaml",
                       "scenario: replay\nduration_s: 3\nseed: 99\n"
                       "model: {name: vehicle, solver: {method: rk3, substeps: 2}}\n"
                       "operator:\n  sources: {rec: {kind: replay, file: rec/operator.csv}}\n"
                       "  channels:\n    steering_wheel_angle_rad: {source: rec}\n"
                       "    throttle: {source: rec}\n"
                       "controller: {drive: {mode: pedals, max_drive_torque_Nm: 4000}}\n"
                       "outputs:\n  logs:\n    - {file: log.csv, signals: \"*\", decimation: 10}\n"
                       "    - {file: operator.csv, signals: [operator.*], decimation: 20}\n");
  const auto b = run_file(g, dir / "play", 3.0);
  ASSERT_EQ(b.status, "completed") << b.failure;
  EXPECT_EQ(test::slurp(dir / "rec" / "operator.csv"), test::slurp(dir / "play" / "operator.csv"));
  EXPECT_EQ(test::slurp(dir / "rec" / "log.csv"), test::slurp(dir / "play" / "log.csv"))
      << "the replayed run must reproduce the recorded one bit for bit";
  const auto j = summary(dir / "play");
  EXPECT_EQ(j["operator_sources"][0]["kind"], "replay");
  EXPECT_EQ(j["operator_sources"][0]["frames"], 300);
}

TEST(Simulation, ReplayRejectsBrokenLogsNamingFileAndLine) {
  const auto dir = test::temp_dir("replay_bad");
  test::write_file(dir / "bad.csv", "t [s],operator.throttle [1]\n0,0.1\n0.01,zero\n");
  const std::string g = test::write_file(dir / "s.yaml",
                                         "scenario: s\nduration_s: 1\nmodel: {name: vehicle}\n"
                                         "operator: {sources: {r: {kind: replay, file: bad.csv}}}\n");
  try {
    Simulation::load(g, default_registry());
    FAIL();
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("operator.sources.r.file: "), std::string::npos) << m;
    EXPECT_NE(m.find("bad.csv:3: column \"operator.throttle\": \"zero\" is not a finite number"),
              std::string::npos)
        << m;
  }
}

TEST(Simulation, StopRequestFinishesCleanlyWithACompleteLog) {
  const auto dir = test::temp_dir("stop");
  std::atomic<bool> stop{true};
  const auto r = run_file(test::scenario_path("vehicle_demo.yaml"), dir, 45.0, std::nullopt, nullptr,
                          std::nullopt, &stop);
  EXPECT_EQ(r.status, "stopped");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "log.csv"));
  EXPECT_EQ(summary(dir)["stop_reason"], "signal");
}

TEST(Simulation, RealTimeModeOnAVirtualClockUsesTheThreadedLogger) {
  const auto dir = test::temp_dir("realtime");
  VirtualClock clock;
  clock.wake_latency_ns = 20'000;
  const auto r =
      run_file(test::scenario_path("vehicle_demo.yaml"), dir, 2.0, std::nullopt, &clock, RunMode::kRealtime);
  ASSERT_EQ(r.status, "completed") << r.failure;
  const auto j = summary(dir);
  EXPECT_EQ(j["mode"], "realtime");
  EXPECT_EQ(j["loop"]["wake_latency"]["count"], 4000);
  EXPECT_EQ(j["loop"]["wake_latency"]["max_us"], 20.0);
  EXPECT_EQ(j["logs"][0]["rows"], 200);
  EXPECT_EQ(j["logs"][0]["dropped_rows"], 0);
  const std::string log = test::slurp(dir / "log.csv");
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 201);
}

TEST(Simulation, ARealTimeRunEndsWithAVerdictInItsReportAndSummary) {
  {
    const auto dir = test::temp_dir("verdict_kept");
    VirtualClock clock;
    clock.wake_latency_ns = 20'000;
    const auto r = run_file(test::scenario_path("vehicle_demo.yaml"), dir, 1.0, std::nullopt, &clock,
                            RunMode::kRealtime);
    ASSERT_EQ(r.status, "completed") << r.failure;
    EXPECT_EQ(r.realtime_verdict.rfind("kept: all 2000 ticks ended before their next deadline", 0), 0u)
        << r.realtime_verdict;
    const auto j = summary(dir);
    EXPECT_EQ(j["realtime"]["kept_real_time"], true);
    EXPECT_EQ(j["realtime"]["verdict"], r.realtime_verdict);
  }
  {
    // Every wake-up 0.6 ms late at 2 kHz: every tick ends after its next deadline.
    const auto dir = test::temp_dir("verdict_not_kept");
    VirtualClock clock;
    clock.wake_latency_ns = 600'000;
    const auto r = run_file(test::scenario_path("vehicle_demo.yaml"), dir, 1.0, std::nullopt, &clock,
                            RunMode::kRealtime);
    ASSERT_EQ(r.status, "completed") << r.failure;
    const auto j = summary(dir);
    EXPECT_EQ(j["realtime"]["kept_real_time"], false);
    EXPECT_EQ(j["loop"]["overruns"], 2000);
    EXPECT_EQ(
        r.realtime_verdict.rfind("NOT kept: 2000 of 2000 ticks overran their next deadline (100.00 %)", 0),
        0u)
        << r.realtime_verdict;
    EXPECT_EQ(j["realtime"]["verdict"], r.realtime_verdict);
  }
  {
    // SIL runs have none.
    const auto dir = test::temp_dir("verdict_sil");
    const auto r = run_file(test::scenario_path("vehicle_demo.yaml"), dir, 0.1);
    EXPECT_TRUE(r.realtime_verdict.empty());
    EXPECT_FALSE(summary(dir).contains("realtime"));
    EXPECT_EQ(summary(dir)["vmsim_version"], version_text());
  }
}

}  // namespace
}  // namespace vmsim
