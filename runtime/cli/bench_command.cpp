// `vmsim bench`: step cost of every model and solver, real-time factor of a SIL scenario, and the
// real-time loop's wake-up latency next to cyclictest's at the same period on the same machine.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runtime/blocks/builtin.h"
#include "runtime/cli/commands.h"
#include "runtime/core/config_node.h"
#include "runtime/integrate/integrator.h"
#include "runtime/model/model_instance.h"
#include "runtime/sched/clock.h"
#include "runtime/sched/histogram.h"
#include "runtime/sched/loop.h"

namespace vmsim::cli {
namespace {

using Clock = std::chrono::steady_clock;

// [us] median over 5 repetitions of the time per call of f, each repetition ~0.1 s or n calls.
template <typename F>
double median_us(F&& f, int n) {
  std::array<double, 5> r{};
  for (auto& v : r) {
    const auto t0 = Clock::now();
    for (int i = 0; i < n; ++i) f();
    v = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / n;
  }
  std::sort(r.begin(), r.end());
  return r[2];
}

struct CyclicResult {
  bool ran = false;
  std::string error;
  Histogram hist;
  double avg_us = 0;
  std::uint64_t overflows = 0;
};

// Runs cyclictest with the same period and loop count and reads its histogram (1 us bins).
CyclicResult run_cyclictest(int period_us, long loops, int fifo_priority) {
  CyclicResult r;
  std::string cmd = "cyclictest -q -m -i " + std::to_string(period_us) + " -l " + std::to_string(loops) +
                    " -h 10000" +
                    (fifo_priority > 0 ? " -p " + std::to_string(fifo_priority) : std::string()) + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) {
    r.error = "cannot start cyclictest";
    return r;
  }
  char line[512];
  std::uint64_t total = 0;
  while (std::fgets(line, sizeof line, p) != nullptr) {
    long us = 0;
    unsigned long long n = 0;
    if (line[0] != '#' && std::sscanf(line, "%ld %llu", &us, &n) == 2) {
      for (unsigned long long k = 0; k < n; ++k) r.hist.record(us * 1000 + 500);
      total += n;
    } else if (std::sscanf(line, "# Avg Latencies: %ld", &us) == 1) {
      r.avg_us = static_cast<double>(us);
    } else if (std::sscanf(line, "# Histogram Overflows: %llu", &n) == 1) {
      r.overflows = n;
    }
  }
  const int rc = pclose(p);
  if (rc != 0 || total == 0) {
    r.error =
        rc == 127 * 256 || total == 0
            ? "cyclictest not found or printed no histogram (Debian package rt-tests; ci/setup installs it)"
            : "cyclictest exited with status " + std::to_string(rc);
    return r;
  }
  for (std::uint64_t k = 0; k < r.overflows; ++k) r.hist.record(10'000'000);
  r.ran = true;
  return r;
}

nlohmann::json hist_json(const Histogram& h) {
  return {{"count", h.count()},
          {"min_us", static_cast<double>(h.min_ns()) / 1e3},
          {"mean_us", h.mean_ns() / 1e3},
          {"p50_us", static_cast<double>(h.quantile_ns(0.5)) / 1e3},
          {"p99_us", static_cast<double>(h.quantile_ns(0.99)) / 1e3},
          {"p999_us", static_cast<double>(h.quantile_ns(0.999)) / 1e3},
          {"max_us", static_cast<double>(h.max_ns()) / 1e3}};
}

void print_hist_row(const char* what, const Histogram& h) {
  std::printf("  %-34s %8.1f %8.1f %8.0f %8.0f %8.0f %9.1f\n", what, static_cast<double>(h.min_ns()) / 1e3,
              h.mean_ns() / 1e3, static_cast<double>(h.quantile_ns(0.5)) / 1e3,
              static_cast<double>(h.quantile_ns(0.99)) / 1e3, static_cast<double>(h.quantile_ns(0.999)) / 1e3,
              static_cast<double>(h.max_ns()) / 1e3);
}

/// A model's derivatives without its generated Jacobian: Rosenbrock then takes finite differences.
class WithoutJacobian final : public OdeRhs {
 public:
  explicit WithoutJacobian(OdeRhs& f) : f_(f) {}
  int size() const noexcept override { return f_.size(); }
  void derivatives(double t, const double* x, double* dx) noexcept override { f_.derivatives(t, x, dx); }

 private:
  OdeRhs& f_;
};

}  // namespace

int run_bench(const BenchArgs& a) {
  nlohmann::json out;
  // 1. Step cost per model and solver at the 2 kHz plant period.
  std::printf("vmsim bench: step cost per model (median of 5 repetitions, 0.5 ms step)\n");
  std::printf("  %-16s %-40s %12s %14s\n", "model", "solver", "us/step", "x real time");
  nlohmann::json steps = nlohmann::json::array();
  const Method methods[] = {Method::kEuler, Method::kHeun,   Method::kRk3,
                            Method::kRk4,   Method::kDopri5, Method::kRosenbrock};
  const int n_calls = std::max(1, a.steps);
  for (const auto* info : builtin_models()) {
    ModelInstance m(*info);
    const double h = info->kind == gen::ModelKind::kDiscrete ? info->baked_step_s : 0.0005;
    auto report = [&](const std::string& solver, double us) {
      std::printf("  %-16s %-40s %12.2f %14.0f\n", info->name, solver.c_str(), us, h * 1e6 / us);
      steps.push_back({{"model", info->name}, {"solver", solver}, {"us_per_step", us}, {"step_s", h}});
    };
    if (info->kind == gen::ModelKind::kDiscrete) {
      std::vector<double> xn(static_cast<size_t>(info->num_states));
      double t = 0;
      report("discrete", median_us(
                             [&] {
                               m.compute_outputs();
                               info->update(t, m.states().data(), m.inputs().data(), m.param_slots().data(),
                                            xn.data());
                               std::copy(xn.begin(), xn.end(), m.states().begin());
                               t += h;
                             },
                             n_calls));
      continue;
    }
    for (Method meth : methods) {
      Integrator integ(meth, m.size());
      m.reset();
      double t = 0;
      report(std::string(method_name(meth)),
             median_us(
                 [&] {
                   m.compute_outputs();
                   integ.step(m, t, h, m.states().data());
                   t += h;
                 },
                 meth == Method::kRosenbrock ? std::max(1, n_calls / 10) : n_calls));
    }
    if (info->jacobian != nullptr) {  // against Rosenbrock with finite differences instead
      Integrator integ(Method::kRosenbrock, m.size());
      WithoutJacobian fd(m);
      m.reset();
      double t = 0;
      report("rosenbrock (finite-difference Jacobian)", median_us(
                                                            [&] {
                                                              m.compute_outputs();
                                                              integ.step(fd, t, h, m.states().data());
                                                              t += h;
                                                            },
                                                            std::max(1, n_calls / 10)));
    }
    if (info->step_raw != nullptr) {  // what `solver: baked` runs: its outputs from the first stage
      m.reset();
      report(std::string("baked ") + info->baked_solver, median_us([&] { m.baked_steps(1); }, n_calls));
    }
    m.reset();
    report("outputs()", median_us([&] { m.compute_outputs(); }, n_calls));
  }
  out["step_cost"] = steps;

  // 2. Real-time factor of a whole SIL scenario.
  const auto tmp = std::filesystem::temp_directory_path() / ("vmsim_bench_" + std::to_string(::getpid()));
  ScenarioOverrides ov;
  ov.duration_s = a.sil_duration_s;
  ov.out_dir = tmp.string();
  ov.mode = RunMode::kSil;
  double period_s = 0.0005;
  try {
    auto sim = Simulation::load(a.scenario, default_registry(), ov);
    period_s = sim->scheduler().base_period_s();
    MonotonicClock clock;
    RunControl ctl;
    ctl.report = nullptr;
    FILE* devnull = std::fopen("/dev/null", "w");
    ctl.report = devnull;
    const auto rep = sim->run(clock, ctl);
    if (devnull != nullptr) std::fclose(devnull);
    const double rtf = rep.outcome.wall_s > 0 ? rep.outcome.sim_s / rep.outcome.wall_s : 0.0;
    std::printf("\nSIL scenario %s: %.1f s simulated in %.3f s wall: %.1fx real time (%s)\n",
                a.scenario.c_str(), rep.outcome.sim_s, rep.outcome.wall_s, rtf, rep.status.c_str());
    out["sil"] = {{"scenario", a.scenario},
                  {"sim_s", rep.outcome.sim_s},
                  {"wall_s", rep.outcome.wall_s},
                  {"real_time_factor", rtf},
                  {"status", rep.status}};
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vmsim bench: %s\n", e.what());
    std::filesystem::remove_all(tmp);
    return kExitUsage;
  }

  // 3. Wake-up latency of the real-time loop, then cyclictest at the same period.
  if (!a.skip_realtime) {
    ov.duration_s = a.rt_seconds;
    ov.mode = RunMode::kRealtime;
    ov.fifo_priority = a.fifo_priority;
    auto sim = Simulation::load(a.scenario, default_registry(), ov);
    MonotonicClock clock;
    FILE* devnull = std::fopen("/dev/null", "w");
    RunControl ctl;
    ctl.report = devnull;
    ctl.stop = stop_flag();
    install_signal_handlers();
    // The loop statistics are what the run prints; run the loop here to keep them.
    const auto rep = sim->run(clock, ctl);
    if (devnull != nullptr) std::fclose(devnull);
    std::ifstream sf(rep.summary_path);
    nlohmann::json summary = nlohmann::json::parse(sf, nullptr, false);
    const int period_us = static_cast<int>(std::lround(period_s * 1e6));
    std::printf(
        "\nwake-up latency at %d us period, %.0f s, %s [us]:\n", period_us, a.rt_seconds,
        a.fifo_priority > 0 ? ("SCHED_FIFO " + std::to_string(a.fifo_priority)).c_str() : "SCHED_OTHER");
    std::printf("  %-34s %8s %8s %8s %8s %8s %9s\n", "", "min", "mean", "p50", "p99", "p99.9", "max");
    const auto& wl = summary["loop"]["wake_latency"];
    if (!summary.is_discarded()) {
      std::printf("  %-34s %8.1f %8.1f %8.0f %8.0f %8.0f %9.1f\n", "vmsim run --mode realtime",
                  wl.value("min_us", 0.0), wl.value("mean_us", 0.0), wl.value("p50_us", 0.0),
                  wl.value("p99_us", 0.0), wl.value("p999_us", 0.0), wl.value("max_us", 0.0));
      out["realtime"] = {{"wake_latency", wl},
                         {"overruns", summary["loop"]["overruns"]},
                         {"tick_exec", summary["loop"]["tick_exec"]}};
    }
    if (!a.skip_cyclictest) {
      const long loops = std::lround(a.rt_seconds / period_s);
      const auto c = run_cyclictest(period_us, loops, a.fifo_priority);
      if (c.ran) {
        print_hist_row(("cyclictest -m -i " + std::to_string(period_us)).c_str(), c.hist);
        out["cyclictest"] = hist_json(c.hist);
        out["cyclictest"]["overflows_over_10ms"] = c.overflows;
      } else {
        std::printf("  cyclictest: NOT RUN: %s\n", c.error.c_str());
        out["cyclictest"] = {{"error", c.error}};
      }
    }
  }
  std::filesystem::remove_all(tmp);
  if (!a.json_path.empty()) {
    std::ofstream f(a.json_path);
    f << out.dump(2) << "\n";
    std::printf("\nbench results: %s\n", a.json_path.c_str());
  }
  return kExitOk;
}

}  // namespace vmsim::cli
