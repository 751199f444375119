#include "runtime/scenario/simulation.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "runtime/core/names.h"
#include "runtime/model/model_instance.h"
#include "runtime/scenario/loader.h"
#include "runtime/scenario/report.h"

namespace vmsim {
namespace {

std::string number_text(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

const char* overrun_name(OverrunPolicy p) {
  return p == OverrunPolicy::kSkip ? "skip" : p == OverrunPolicy::kStop ? "stop" : "catch_up";
}

std::string hex(std::uint64_t h) {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

// Creates the output folder and removes the summary of an earlier run (there is none while a
// run goes); a failure names the folder and the cause.
void prepare_out_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("output folder " + dir + ": cannot create it: " + ec.message());
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("output folder " + dir + ": is not a folder");
  fs::remove(fs::path(dir) / "summary.json", ec);
  if (ec) {
    throw std::runtime_error("output folder " + dir +
                             ": cannot remove the summary.json of an earlier run: " + ec.message());
  }
}

}  // namespace

std::vector<std::string> ScenarioOverrides::assignments() const {
  std::vector<std::string> a;
  if (duration_s) a.push_back("duration_s=" + number_text(*duration_s));
  if (seed) a.push_back("seed=" + std::to_string(*seed));
  if (out_dir) a.push_back("outputs.folder=" + *out_dir);
  if (mode) a.push_back(std::string("mode=") + (*mode == RunMode::kSil ? "sil" : "realtime"));
  if (speed) a.push_back("realtime.speed=" + number_text(*speed));
  if (overrun) a.push_back(std::string("realtime.overrun=") + overrun_name(*overrun));
  if (fifo_priority) a.push_back("realtime.fifo_priority=" + std::to_string(*fifo_priority));
  if (cpu) a.push_back("realtime.cpu=" + std::to_string(*cpu));
  if (lock_memory) a.push_back(std::string("realtime.lock_memory=") + (*lock_memory ? "true" : "false"));
  a.insert(a.end(), set.begin(), set.end());
  return a;
}

std::unique_ptr<Simulation> Simulation::load(const std::string& path, const Registry& registry,
                                             const ScenarioOverrides& overrides,
                                             std::span<const ExternalTask> tasks) {
  return load(ConfigNode::parse_file(path, overrides.assignments(), "scenario file"), registry, tasks);
}

std::unique_ptr<Simulation> Simulation::load(const ConfigNode& root, const Registry& registry,
                                             std::span<const ExternalTask> tasks) {
  std::unique_ptr<Simulation> sim(new Simulation());
  try {
    ScenarioLoader(*sim, registry).load(root, tasks);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    ConfigError::Place where;
    where.file = root.file();
    throw ConfigError(std::move(where), e.what());
  }
  return sim;
}

Simulation::~Simulation() {
  if (!started_ || ended_) return;
  try {
    finish();  // closes the logs (kept as .part when incomplete) and writes the summary
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vmsim: while ending the run: %s\n", e.what());
  }
}

std::string Simulation::describe() const { return describe_simulation(*this); }

std::uint64_t Simulation::total_ticks() const noexcept {
  return static_cast<std::uint64_t>(std::llround(settings_.duration_s * sched_->base_rate_hz()));
}

double Simulation::time_s() const noexcept {
  return static_cast<double>(sched_->ticks()) * sched_->base_period_s();
}

bool Simulation::done() const noexcept {
  return ended_ || last_.reason != StopReason::kCompleted || sched_->ticks() >= total_ticks();
}

void Simulation::start() {
  if (started_) return;
  started_ = true;
  int i = 0;
  try {
    for (; i < sched_->size(); ++i) sched_->task(i).start();
  } catch (const std::exception& e) {
    // Nothing ran: the tasks started so far end, their outputs stay incomplete (.part), and no
    // summary is written (there is no run to report).
    for (int k = i - 1; k >= 0; --k) {
      sched_->task(k).finish();
      (void)sched_->task(k).close_outputs(false);
    }
    ended_ = true;
    throw std::runtime_error("task '" + std::string(sched_->task(i).name()) +
                             "' could not start: " + e.what());
  }
  step_clock_ = std::make_unique<MonotonicClock>();
  loop_ = std::make_unique<Loop>(*sched_, *step_clock_);
}

RunOutcome Simulation::step(std::uint64_t ticks) {
  start();
  if (done()) return last_;
  const std::uint64_t left = total_ticks() - sched_->ticks();
  const RunOutcome o = loop_->run_sil(std::min(ticks, left));
  last_.reason = o.reason;
  last_.ticks = o.ticks;
  last_.sim_s = o.sim_s;
  last_.wall_s += o.wall_s;
  last_.failed_task = o.failed_task;
  return last_;
}

RunOutcome Simulation::run_until(double t_s) {
  const long long t = std::llround(t_s * sched_->base_rate_hz());
  const auto target = static_cast<std::uint64_t>(t > 0 ? t : 0);
  return step(target > sched_->ticks() ? target - sched_->ticks() : 0);
}

RunReport Simulation::finish(std::FILE* out, bool signalled) {
  start();
  if (ended_) throw std::logic_error("Simulation::finish() called twice");
  sched_->finish();
  RunOutcome o = last_;
  if (o.reason == StopReason::kCompleted && sched_->ticks() < total_ticks())
    o.reason = signalled ? StopReason::kSignal : StopReason::kEndedEarly;
  RunReport rep = report(o, *loop_, false, {}, out);  // stepped: virtual time
  ended_ = true;
  return rep;
}

void Simulation::prepare_outputs() const { prepare_out_dir(settings_.out_dir); }

std::string Simulation::lockstep_refusal() const {
  if (settings_.mode != RunMode::kSil) return "it runs in real time (lockstep runs are SIL only)";
  for (int i = 0; i < sched_->size(); ++i) {
    const Task& t = sched_->task(i);
    if (!t.lockstep_safe()) {
      return "task '" + std::string(t.name()) +
             "' may share a device, a network participant or globals with another instance";
    }
  }
  return {};
}

std::vector<SignalInfo> Simulation::signals() const {
  std::vector<SignalInfo> out;
  const SignalBus& bus = const_cast<Scheduler&>(*sched_).bus();
  for (SignalId i = 0; i < bus.size(); ++i) out.push_back({bus.name(i), bus.unit(i), bus.writer(i)});
  return out;
}

double Simulation::get(std::string_view name) const {
  const SignalBus& bus = const_cast<Scheduler&>(*sched_).bus();
  return bus.read(bus.require(name, "Simulation::get"));
}

void Simulation::set(std::string_view name, double value) {
  if (!std::isfinite(value))
    throw std::invalid_argument("set " + std::string(name) + ": the value is not finite");
  for (int i = 0; i < sched_->size(); ++i) {
    if (sched_->task(i).set_value(name, value)) return;
  }
  std::vector<std::string_view> names;
  const SignalBus& bus = sched_->bus();
  for (SignalId i = 0; i < bus.size(); ++i) names.emplace_back(bus.name(i));
  throw std::invalid_argument("set " + std::string(name) +
                              ": no task holds that value (settable: operator.<channel>, ref.<name>, "
                              "<model>.<held input>)" +
                              did_you_mean(name, names));
}

std::string Simulation::fingerprint() const {
  std::ostringstream os;
  os << "base " << number_text(sched_->base_rate_hz()) << "\n";
  for (int i = 0; i < sched_->size(); ++i) {
    const auto& sp = sched_->spec(i);
    os << sched_->task(i).name() << " " << sp.divisor << " " << sched_->task(i).observer() << "\n";
  }
  const SignalBus& bus = const_cast<Scheduler&>(*sched_).bus();
  for (SignalId i = 0; i < bus.size(); ++i)
    os << bus.name(i) << " [" << bus.unit(i) << "] " << bus.writer(i) << "\n";
  return hex(name_hash(os.str()));
}

std::string build_id() {
  std::ostringstream os;
  os << "vmsim " << VMSIM_VERSION;
  for (const auto* m : builtin_models()) {
    os << " " << m->name << ":" << m->num_states << "/" << m->num_inputs << "/" << m->num_outputs << "/"
       << m->num_param_slots;
    for (int i = 0; i < m->num_states; ++i) os << " " << m->states[i].name;
    for (int i = 0; i < m->num_params; ++i)
      os << " " << m->params[i].name << "=" << number_text(m->params[i].default_value);
  }
  return "vmsim " + std::string(VMSIM_VERSION) + " models " + hex(name_hash(os.str()));
}

std::string Simulation::checkpoint_refusal() const {
  StateWriter w;
  const std::string refused = sched_->save(w);
  if (refused.empty()) return {};
  const int i = sched_->find(refused);
  return "task '" + refused +
         "': " + (i >= 0 ? sched_->task(i).save_refusal() : std::string("cannot save its state"));
}

std::vector<std::uint8_t> Simulation::checkpoint() const {
  StateWriter w;
  w.tag("VMSIMCKP");
  w.u64(kCheckpointVersion);
  w.str(build_id());
  w.str(settings_.name);
  w.str(fingerprint());
  const std::string refused = sched_->save(w);
  if (!refused.empty()) throw CheckpointError("checkpoint: " + checkpoint_refusal());
  w.tag("end");
  return w.take();
}

void Simulation::restore(std::span<const std::uint8_t> blob) {
  if (ended_) throw std::logic_error("Simulation::restore() after finish()");
  StateReader r(blob);
  // Sources open (and reset) when the run starts: restore after that.
  start();
  try {
    r.tag("VMSIMCKP");
  } catch (const CheckpointError&) {
    throw CheckpointError("checkpoint: not a vmsim checkpoint (no VMSIMCKP header)");
  }
  const auto version = r.u64();
  if (version != kCheckpointVersion) {
    throw CheckpointError("checkpoint: format version " + std::to_string(version) +
                          ", this build reads version " + std::to_string(kCheckpointVersion));
  }
  const std::string build = r.str();
  if (build != build_id())
    throw CheckpointError("checkpoint: made by another build (" + build + "; this is " + build_id() + ")");
  const std::string name = r.str();
  const std::string fp = r.str();
  if (name != settings_.name || fp != fingerprint()) {
    throw CheckpointError("checkpoint: made by scenario '" + name +
                          "' with other tasks, rates or signals than '" + settings_.name + "' has here");
  }
  sched_->restore(r);
  r.tag("end");
  if (!r.at_end()) throw CheckpointError("checkpoint: unexpected data after the end");
}

namespace {

RunOutcome merged(const RunOutcome& first, RunOutcome then) {
  then.wall_s += first.wall_s;
  return then;
}

}  // namespace

RunReport Simulation::run(Clock& clock, const RunControl& ctl) {
  if (ended_) throw std::logic_error("Simulation::run() after finish()");
  prepare_out_dir(settings_.out_dir);
  start();
  const std::uint64_t left = total_ticks() > sched_->ticks() ? total_ticks() - sched_->ticks() : 0;
  Loop loop(*sched_, clock, ctl.stop);
  std::vector<std::string> warnings;
  RunOutcome o;
  {
    RunMonitor monitor(loop, *sched_, settings_.mode == RunMode::kRealtime, settings_.duration_s,
                       ctl.progress ? ctl.progress_to : nullptr, ctl.dump, ctl.report);
    if (settings_.mode == RunMode::kSil) {
      o = run_sil_with_checkpoint(loop, left, ctl);
    } else {
      warnings = apply_realtime_setup(settings_.realtime);
      for (const auto& w : warnings)
        std::fprintf(ctl.report != nullptr ? ctl.report : stderr, "vmsim: warning: %s\n", w.c_str());
      o = loop.run_realtime(left, settings_.realtime);
    }
  }
  last_ = o;
  sched_->finish();
  RunReport rep = report(o, loop, settings_.mode == RunMode::kRealtime, std::move(warnings), ctl.report);
  ended_ = true;
  return rep;
}

RunOutcome Simulation::run_sil_with_checkpoint(Loop& loop, std::uint64_t ticks, const RunControl& ctl) {
  if (!ctl.checkpoint_at_s) return loop.run_sil(ticks);
  const auto at = static_cast<std::uint64_t>(std::llround(*ctl.checkpoint_at_s * sched_->base_rate_hz()));
  const std::uint64_t before = at > sched_->ticks() ? std::min(ticks, at - sched_->ticks()) : 0;
  const RunOutcome first = loop.run_sil(before);
  if (first.reason != StopReason::kCompleted || sched_->ticks() != at) return first;
  const std::vector<std::uint8_t> blob = checkpoint();
  write_atomically(ctl.checkpoint_path, std::string(blob.begin(), blob.end()));
  if (ctl.report != nullptr) {
    std::fprintf(ctl.report, "vmsim: checkpoint at t = %.6f s written to %s (%zu bytes)\n", time_s(),
                 ctl.checkpoint_path.c_str(), blob.size());
  }
  return merged(first, loop.run_sil(ticks - before));
}

RunReport Simulation::report(const RunOutcome& o, const Loop& loop, bool real_time,
                             std::vector<std::string> warnings, std::FILE* out) {
  RunReport rep;
  rep.outcome = o;
  rep.warnings = std::move(warnings);
  const bool failed = o.reason == StopReason::kTaskFailed || o.reason == StopReason::kOverrun;
  rep.status = failed ? "failed" : o.reason == StopReason::kCompleted ? "completed" : "stopped";
  if (o.reason == StopReason::kTaskFailed && o.failed_task >= 0) {
    rep.failure = sched_->task(o.failed_task).failure();
    if (rep.failure.empty())
      rep.failure = "task '" + std::string(sched_->task(o.failed_task).name()) + "' failed";
  } else if (o.reason == StopReason::kOverrun) {
    char b[160];
    std::snprintf(b, sizeof b, "tick %llu overran its deadline by %.1f us (overrun policy: stop)",
                  static_cast<unsigned long long>(o.ticks),
                  static_cast<double>(loop.stats().max_lateness_ns) / 1e3);
    rep.failure = b;
  }
  for (int i : sched_->added_order()) {
    const std::string err = sched_->task(i).close_outputs(!failed);
    if (err.empty()) continue;
    rep.status = "failed";
    rep.failure += (rep.failure.empty() ? "" : "; ") + err;
  }
  rep.exit_code = rep.status == "failed" ? 1 : 0;
  if (real_time) rep.realtime_verdict = realtime_verdict(loop.stats()).text;
  std::vector<TaskStats> stats(static_cast<size_t>(sched_->size()));
  sched_->copy_stats(stats);
  nlohmann::json summary = summary_json(*this, rep, loop.stats(), stats);
  for (const auto& l : summary["logs"]) rep.logs.push_back(l["file"].get<std::string>());
  if (out != nullptr) {
    std::fprintf(out, "vmsim run %s: %s after %.3f s simulated in %.3f s wall (%.1fx real time)%s\n",
                 settings_.name.c_str(), rep.status.c_str(), o.sim_s, o.wall_s,
                 o.wall_s > 0 ? o.sim_s / o.wall_s : 0.0, o.reason == StopReason::kSignal ? " (signal)" : "");
    if (!rep.failure.empty()) std::fprintf(out, "  FAILED: %s\n", rep.failure.c_str());
    std::fprintf(out, "%s",
                 format_stats(*sched_, settings_.mode == RunMode::kRealtime, loop.stats(), stats).c_str());
  }
  if (!settings_.write_summary) return rep;
  const std::string path = (std::filesystem::path(settings_.out_dir) / "summary.json").string();
  try {
    std::filesystem::create_directories(settings_.out_dir);
    // Names that are not UTF-8 (a folder or log name from the command line) are written with
    // U+FFFD in place of the bytes JSON cannot hold.
    write_atomically(path, summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    rep.summary_path = path;  // only a summary that was written is reported
  } catch (const std::exception& e) {
    rep.status = "failed";
    rep.failure +=
        std::string(rep.failure.empty() ? "" : "; ") + "summary " + path + " not written: " + e.what();
    rep.exit_code = 1;
    if (out != nullptr) std::fprintf(out, "  FAILED: summary %s not written: %s\n", path.c_str(), e.what());
  }
  return rep;
}

}  // namespace vmsim
