#include "runtime/scenario/report.h"

#include <unistd.h>
#include <cerrno>
#include <cstring>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "runtime/scenario/simulation.h"

namespace vmsim {
namespace fs = std::filesystem;

std::string describe_simulation(const Simulation& sim) {
  const ScenarioSettings& s = sim.settings();
  const Scheduler& sched = sim.scheduler();
  std::ostringstream os;
  os << "scenario " << s.name << " (" << s.file << "): " << s.duration_s << " s, seed " << s.seed << ", "
     << (s.mode == RunMode::kSil ? "sil" : "realtime") << ", automation " << s.automation_mode << "\n";
  if (!s.description.empty()) os << "  " << s.description << "\n";
  os << "rate table (base " << sched.base_rate_hz() << " Hz):\n" << sched.table();
  for (int i : sched.added_order()) {
    if (!sched.task(i).observer()) os << sched.task(i).describe();
  }
  os << "outputs: " << s.out_dir << "/\n";
  for (int i : sched.added_order()) {
    if (sched.task(i).observer()) os << sched.task(i).describe();
  }
  return os.str();
}

std::string format_stats(const Scheduler& sched, bool realtime, const LoopStats& loop,
                         const std::vector<TaskStats>& tasks) {
  std::ostringstream os;
  os << "execution time per task:\n";
  char line[256];
  for (int i = 0; i < sched.size() && i < static_cast<int>(tasks.size()); ++i) {
    const auto& t = tasks[static_cast<size_t>(i)];
    std::snprintf(line, sizeof line, "  %-16s %6.0f Hz  %s, over budget %llu\n",
                  std::string(sched.task(i).name()).c_str(), sched.base_rate_hz() / sched.spec(i).divisor,
                  t.exec.summary_us().c_str(), static_cast<unsigned long long>(t.budget_overruns));
    os << line;
  }
  os << "  whole tick              " << loop.tick_exec.summary_us() << "\n";
  if (realtime) {
    os << "wake-up latency:      " << loop.wake_latency.summary_us() << "\n";
    std::snprintf(
        line, sizeof line, "overruns %llu, missed periods %llu, catch-up ticks %llu, max lateness %.1f us\n",
        static_cast<unsigned long long>(loop.overruns), static_cast<unsigned long long>(loop.missed_periods),
        static_cast<unsigned long long>(loop.catchup_ticks), static_cast<double>(loop.max_lateness_ns) / 1e3);
    os << line;
  }
  return os.str();
}

namespace {

// A duration for people: "85.2 us", "1.250 ms".
std::string duration_text(std::int64_t ns) {
  char b[64];
  if (ns >= 1'000'000) {
    std::snprintf(b, sizeof b, "%.3f ms", static_cast<double>(ns) / 1e6);
  } else {
    std::snprintf(b, sizeof b, "%.1f us", static_cast<double>(ns) / 1e3);
  }
  return b;
}

}  // namespace

RealtimeVerdict realtime_verdict(const LoopStats& loop) {
  RealtimeVerdict v;
  v.kept = loop.overruns == 0;
  char b[320];
  if (v.kept) {
    std::snprintf(b, sizeof b,
                  "kept: all %llu ticks ended before their next deadline (wake-up latency max %s)",
                  static_cast<unsigned long long>(loop.ticks),
                  duration_text(loop.wake_latency.count() > 0 ? loop.wake_latency.max_ns() : 0).c_str());
  } else {
    std::snprintf(
        b, sizeof b,
        "NOT kept: %llu of %llu ticks overran their next deadline (%.2f %%), %llu periods missed, "
        "%llu catch-up ticks, max lateness %s",
        static_cast<unsigned long long>(loop.overruns), static_cast<unsigned long long>(loop.ticks),
        loop.ticks > 0 ? 100.0 * static_cast<double>(loop.overruns) / static_cast<double>(loop.ticks) : 100.0,
        static_cast<unsigned long long>(loop.missed_periods),
        static_cast<unsigned long long>(loop.catchup_ticks), duration_text(loop.max_lateness_ns).c_str());
  }
  v.text = b;
  return v;
}

std::string version_text() {
  const std::string git = VMSIM_GIT_DESCRIBE;
  return git.empty() ? std::string(VMSIM_VERSION) : std::string(VMSIM_VERSION) + " (git " + git + ")";
}

namespace {

nlohmann::json histogram_json(const Histogram& h) {
  nlohmann::json j;
  j["count"] = h.count();
  j["min_us"] = static_cast<double>(h.min_ns()) / 1e3;
  j["mean_us"] = h.mean_ns() / 1e3;
  j["p50_us"] = static_cast<double>(h.quantile_ns(0.5)) / 1e3;
  j["p99_us"] = static_cast<double>(h.quantile_ns(0.99)) / 1e3;
  j["p999_us"] = static_cast<double>(h.quantile_ns(0.999)) / 1e3;
  j["max_us"] = static_cast<double>(h.max_ns()) / 1e3;
  nlohmann::json lo = nlohmann::json::array(), n = nlohmann::json::array();
  for (int i = 0; i < Histogram::kBins; ++i) {
    if (h.bin(i) == 0) continue;
    lo.push_back(static_cast<double>(Histogram::bin_lower_ns(i)) / 1e3);
    n.push_back(h.bin(i));
  }
  j["histogram"] = {{"bin_lower_us", lo}, {"count", n}};
  return j;
}

nlohmann::json tasks_json(const Scheduler& sched, const std::vector<TaskStats>& stats) {
  nlohmann::json tasks = nlohmann::json::array();
  for (int i = 0; i < sched.size(); ++i) {
    const auto& sp = sched.spec(i);
    const auto& st = stats[static_cast<size_t>(i)];
    tasks.push_back({{"name", std::string(sched.task(i).name())},
                     {"rate_hz", sched.base_rate_hz() / sp.divisor},
                     {"divisor", sp.divisor},
                     {"budget_us", sp.budget_s * 1e6},
                     {"priority", sp.priority},
                     {"phase", sched.task(i).observer() ? "observe" : "compute"},
                     {"runs", st.runs},
                     {"budget_overruns", st.budget_overruns},
                     {"exec", histogram_json(st.exec)}});
  }
  return tasks;
}

}  // namespace

nlohmann::json summary_json(const Simulation& sim, const RunReport& rep, const LoopStats& ls,
                            const std::vector<TaskStats>& stats) {
  const ScenarioSettings& s = sim.settings();
  const Scheduler& sched = sim.scheduler();
  nlohmann::json j;
  j["vmsim_summary_version"] = 1;
  j["vmsim_version"] = version_text();
  j["scenario"] = s.name;
  j["file"] = s.file;
  j["seed"] = s.seed;
  j["mode"] = s.mode == RunMode::kSil ? "sil" : "realtime";
  j["automation"] = s.automation_mode;
  j["status"] = rep.status;
  j["stop_reason"] = stop_reason_name(rep.outcome.reason);
  if (!rep.failure.empty()) j["failure"] = rep.failure;
  j["ticks"] = rep.outcome.ticks;
  j["sim_time_s"] = rep.outcome.sim_s;
  j["wall_time_s"] = rep.outcome.wall_s;
  j["real_time_factor"] = rep.outcome.wall_s > 0 ? rep.outcome.sim_s / rep.outcome.wall_s : 0.0;
  j["base_rate_hz"] = sched.base_rate_hz();
  if (s.mode == RunMode::kRealtime) {
    const char* pol[] = {"skip", "catch_up", "stop"};
    const RealtimeOptions& rt = s.realtime;
    j["realtime"] = {{"speed", rt.speed},
                     {"overrun_policy", pol[static_cast<int>(rt.overrun)]},
                     {"fifo_priority", rt.fifo_priority},
                     {"cpu", rt.cpu},
                     {"lock_memory", rt.lock_memory},
                     {"warnings", rep.warnings}};
    if (!rep.realtime_verdict.empty()) {  // the loop ran against the wall clock (not stepped)
      j["realtime"]["kept_real_time"] = realtime_verdict(ls).kept;
      j["realtime"]["verdict"] = rep.realtime_verdict;
    }
  }
  j["tasks"] = tasks_json(sched, stats);
  j["loop"] = {{"ticks", ls.ticks},
               {"overruns", ls.overruns},
               {"missed_periods", ls.missed_periods},
               {"catchup_ticks", ls.catchup_ticks},
               {"max_lateness_us", static_cast<double>(ls.max_lateness_ns) / 1e3},
               {"tick_exec", histogram_json(ls.tick_exec)},
               {"wake_latency", histogram_json(ls.wake_latency)}};
  j["models"] = nlohmann::json::array();
  j["logs"] = nlohmann::json::array();
  j["operator_sources"] = nlohmann::json::array();
  for (int i : sched.added_order()) sched.task(i).summarize(j);
  return j;
}

void write_atomically(const std::string& path, const std::string& text) {
  const std::string part = path + ".part";
  const auto dir = fs::path(path).parent_path();
  const std::string folder = " (folder " + (dir.empty() ? std::string(".") : dir.string()) + ")";
  {
    std::ofstream f(part);
    if (!f) throw std::runtime_error("cannot create " + part + folder + ": " + std::strerror(errno));
    f << text;
    if (!f.flush()) throw std::runtime_error("write error on " + part + folder + ": " + std::strerror(errno));
  }
  std::error_code ec;
  fs::rename(part, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + part + " to " + path + folder + ": " + ec.message());
}

RunMonitor::RunMonitor(Loop& loop, const Scheduler& sched, bool realtime, double duration_s,
                       std::FILE* progress, std::atomic<bool>* dump, std::FILE* out)
    : loop_(loop),
      sched_(sched),
      realtime_(realtime),
      duration_s_(duration_s),
      progress_(progress),
      dump_(dump),
      out_(out),
      tick0_(sched.ticks()),
      thread_([this] { main(); }) {}

RunMonitor::~RunMonitor() {
  done_ = true;
  thread_.join();
}

void RunMonitor::main() {
  const bool tty = progress_ != nullptr && isatty(fileno(progress_)) != 0;
  const auto t0 = std::chrono::steady_clock::now();
  // Real time: a status line twice a second; SIL: a progress line once a second.
  const auto every = realtime_ ? std::chrono::milliseconds(500) : std::chrono::milliseconds(1000);
  auto last = t0;
  StatsSnapshot snap;
  bool waiting = false;
  bool printed = false;
  while (!done_.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (dump_ != nullptr && dump_->exchange(false)) {
      loop_.request_snapshot();
      waiting = true;
    }
    if (waiting && loop_.take_snapshot(snap) && out_ != nullptr) {
      waiting = false;
      std::fprintf(out_, "%svmsim: statistics at t = %.3f s\n%s", printed && tty ? "\n" : "", snap.sim_s,
                   format_stats(sched_, realtime_, snap.loop, snap.tasks).c_str());
    }
    const auto now = std::chrono::steady_clock::now();
    if (progress_ != nullptr && now - last >= every) {
      last = now;
      const std::uint64_t ticks = loop_.progress();
      const double sim_t = static_cast<double>(ticks) * sched_.base_period_s();
      const double run_t = static_cast<double>(ticks - std::min(ticks, tick0_)) * sched_.base_period_s();
      const double wall = std::chrono::duration<double>(now - t0).count();
      char rt[128] = "";
      if (realtime_) {
        const std::uint64_t overruns = loop_.overruns_so_far();
        std::snprintf(rt, sizeof rt, ", overruns %llu", static_cast<unsigned long long>(overruns));
        if (overruns > 0) {
          const std::string late = ", max lateness " + duration_text(loop_.max_lateness_so_far_ns());
          std::snprintf(rt + std::strlen(rt), sizeof rt - std::strlen(rt), "%s", late.c_str());
        }
      }
      // On a terminal the line is rewritten in place (\r, then clear to the end of the line).
      std::fprintf(progress_, "%st = %.1f / %.1f s (%.0f%%), %.*fx real time%s%s", tty ? "\r" : "", sim_t,
                   duration_s_, duration_s_ > 0 ? 100.0 * sim_t / duration_s_ : 100.0, realtime_ ? 2 : 1,
                   run_t / wall, rt, tty ? "\033[K" : "\n");
      std::fflush(progress_);
      printed = true;
    }
  }
  if (progress_ != nullptr && tty && printed) std::fprintf(progress_, "\n");
}

}  // namespace vmsim
