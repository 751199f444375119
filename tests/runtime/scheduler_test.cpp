// The rate table: rate-monotonic order, sample-and-hold data crossing between rates whatever the
// order of the tasks, statistics and budgets on virtual time.
#include "runtime/sched/scheduler.h"

#include <gtest/gtest.h>

#include <vector>

#include "runtime/blocks/operator_task.h"
#include "runtime/sched/clock.h"

namespace vmsim {
namespace {

// Writes its tick number to `out` every run.
class Writer final : public Task {
 public:
  Writer(std::string name, std::string out) : name_(std::move(name)), out_(std::move(out)) {}
  std::string_view name() const noexcept override { return name_; }
  void declare(SignalBus& bus) override { id_ = bus.add(out_, "1", name_, -1.0); }
  void connect(const SignalBus&) override {}
  void step(TaskIo& io) noexcept override { io.write(id_, static_cast<double>(io.tick())); }

 private:
  std::string name_, out_;
  SignalId id_ = -1;
};

// Records what it reads from `in` (and when) every run.
class Reader final : public Task {
 public:
  Reader(std::string name, std::string in, bool observer = false)
      : name_(std::move(name)), in_(std::move(in)), observer_(observer) {
    seen.reserve(64);
  }
  std::string_view name() const noexcept override { return name_; }
  bool observer() const noexcept override { return observer_; }
  void connect(const SignalBus& bus) override { id_ = bus.require(in_, name_); }
  void step(TaskIo& io) noexcept override { seen.emplace_back(io.tick(), io.read(id_)); }
  std::vector<std::pair<std::uint64_t, double>> seen;

 private:
  std::string name_, in_;
  bool observer_;
  SignalId id_ = -1;
};

// Takes `cost_ns` of virtual time per run; fails at tick `fail_at`.
class Worker final : public Task {
 public:
  Worker(VirtualClock& c, std::int64_t cost_ns, std::uint64_t fail_at = ~0ULL)
      : clock_(c), cost_(cost_ns), fail_at_(fail_at) {}
  std::string_view name() const noexcept override { return "worker"; }
  void connect(const SignalBus&) override {}
  void step(TaskIo& io) noexcept override {
    clock_.advance(cost_);
    if (io.tick() == fail_at_) io.fail();
  }
  std::string failure() const override { return "worker gave up"; }

 private:
  VirtualClock& clock_;
  std::int64_t cost_;
  std::uint64_t fail_at_;
};

TaskSpec rate(int divisor, int priority = 0) {
  TaskSpec s;
  s.divisor = divisor;
  s.priority = priority;
  return s;
}

TEST(Scheduler, TableIsRateMonotonicComputeBeforeObserve) {
  Scheduler s;
  s.add(std::make_unique<Writer>("slow", "a"), rate(20));
  s.add(std::make_unique<Reader>("obs", "a", true), rate(1));
  s.add(std::make_unique<Writer>("mid_low", "b"), rate(2, 0));
  s.add(std::make_unique<Writer>("fast", "c"), rate(1));
  s.add(std::make_unique<Writer>("mid_high", "d"), rate(2, 5));
  s.connect();
  std::vector<std::string> order;
  for (int i = 0; i < s.size(); ++i) order.emplace_back(s.task(i).name());
  EXPECT_EQ(order, (std::vector<std::string>{"fast", "mid_high", "mid_low", "slow", "obs"}));
  EXPECT_NE(s.table().find("mid_high"), std::string::npos);
}

TEST(Scheduler, RejectsDuplicateNamesAndBadDivisors) {
  Scheduler s;
  s.add(std::make_unique<Writer>("w", "a"), rate(1));
  EXPECT_THROW(s.add(std::make_unique<Writer>("w", "b"), rate(1)), std::invalid_argument);
  EXPECT_THROW(s.add(std::make_unique<Writer>("x", "b"), rate(0)), std::invalid_argument);
  Scheduler t;
  t.add(std::make_unique<Writer>("w1", "a"), rate(1));
  t.add(std::make_unique<Writer>("w2", "a"), rate(1));
  try {
    t.connect();
    FAIL() << "two writers of one signal must be refused";
  } catch (const TaskError& e) {
    EXPECT_EQ(e.task(), "w2");
    EXPECT_NE(std::string(e.what()).find("already written by task 'w1'"), std::string::npos) << e.what();
  }
}

// Runs a fast writer / slow reader pair and the reverse, with the tasks added in either order.
struct Crossing {
  std::vector<std::pair<std::uint64_t, double>> slow_reads_fast, fast_reads_slow, observer;
};
Crossing run_crossing(bool readers_first) {
  Scheduler s;
  VirtualClock clock;
  std::vector<std::pair<std::unique_ptr<Task>, TaskSpec>> tasks;
  auto r1 = std::make_unique<Reader>("slow_reader", "fast_value");
  auto r2 = std::make_unique<Reader>("fast_reader", "slow_value");
  auto r3 = std::make_unique<Reader>("observer", "fast_value", true);
  auto* p1 = r1.get();
  auto* p2 = r2.get();
  auto* p3 = r3.get();
  auto add_readers = [&] {
    s.add(std::move(r1), rate(4));
    s.add(std::move(r2), rate(1));
    s.add(std::move(r3), rate(4));
  };
  if (readers_first) add_readers();
  s.add(std::make_unique<Writer>("fast_writer", "fast_value"), rate(1));
  s.add(std::make_unique<Writer>("slow_writer", "slow_value"), rate(4));
  if (!readers_first) add_readers();
  s.connect();
  for (int k = 0; k < 12; ++k) EXPECT_EQ(s.tick(clock), Scheduler::TickResult::kOk);
  return {p1->seen, p2->seen, p3->seen};
}

TEST(Scheduler, RateTransitionsAreSampleAndHoldAndOrderIndependent) {
  const Crossing a = run_crossing(true);
  const Crossing b = run_crossing(false);
  using V = std::vector<std::pair<std::uint64_t, double>>;
  // Slow reader (every 4th tick) samples the fast writer's value of the previous tick.
  EXPECT_EQ(a.slow_reads_fast, (V{{0, -1.0}, {4, 3.0}, {8, 7.0}}));
  // Fast reader sees the slow writer's value held until it writes again (visible one tick later).
  V want;
  for (std::uint64_t k = 0; k < 12; ++k)
    want.emplace_back(k, k == 0 ? -1.0 : static_cast<double>((k - 1) / 4 * 4));
  EXPECT_EQ(a.fast_reads_slow, want);
  // An observer sees the values of its own tick.
  EXPECT_EQ(a.observer, (V{{0, 0.0}, {4, 4.0}, {8, 8.0}}));
  EXPECT_EQ(a.slow_reads_fast, b.slow_reads_fast);
  EXPECT_EQ(a.fast_reads_slow, b.fast_reads_slow);
  EXPECT_EQ(a.observer, b.observer);
}

TEST(Scheduler, StatisticsBudgetsAndFailuresOnVirtualTime) {
  VirtualClock clock;
  Scheduler s;
  TaskSpec spec = rate(2);
  spec.budget_s = 50e-6;
  s.add(std::make_unique<Worker>(clock, 80'000, 6), spec);  // 80 us per run, budget 50 us
  s.connect();
  Scheduler::TickResult r = Scheduler::TickResult::kOk;
  int k = 0;
  for (; k < 20 && r == Scheduler::TickResult::kOk; ++k) r = s.tick(clock);
  EXPECT_EQ(r, Scheduler::TickResult::kFailed);
  EXPECT_EQ(k, 7);  // runs at ticks 0, 2, 4 and 6, failing at 6
  const TaskStats& st = s.stats(0);
  EXPECT_EQ(st.exec.min_ns(), 80'000);
  EXPECT_EQ(st.exec.max_ns(), 80'000);
  EXPECT_EQ(st.runs, 4u);
  EXPECT_EQ(st.budget_overruns, 4u);
  EXPECT_EQ(s.failed_task(), 0);
  EXPECT_EQ(s.task(0).failure(), "worker gave up");
}

// A wheel that records the feedback it is sent.
class FeedbackProbe final : public hal::OperatorSource {
 public:
  std::string_view name() const noexcept override { return "probe"; }
  bool open() override { return true; }
  const hal::SourceStatus& poll(double, hal::OperatorInputs& out) noexcept override {
    out.valid = true;
    return st_;
  }
  void apply_feedback(const hal::OperatorFeedback& fb) noexcept override {
    last = fb;
    ++calls;
  }
  const hal::SourceStatus& status() const noexcept override { return st_; }
  hal::ChannelSet channels() const noexcept override { return hal::ChannelSet::all(); }
  hal::OperatorFeedback last;
  int calls = 0;

 private:
  hal::SourceStatus st_;
};

TEST(OperatorFeedback, TheAutomationsWheelTorqueReachesTheSources) {
  for (const bool with_automation : {false, true}) {
    Scheduler s;
    auto probe = std::make_unique<FeedbackProbe>();
    FeedbackProbe* p = probe.get();
    std::vector<OperatorTask::NamedSource> sources;
    sources.push_back({"wheel", "probe", std::move(probe)});
    s.add(std::make_unique<OperatorTask>(std::move(sources), OperatorTask::Channels{}), TaskSpec{});
    if (with_automation)
      s.add(std::make_unique<Writer>("automation", "automation.steering_torque_Nm"), TaskSpec{});
    s.connect();
    VirtualClock clock;
    for (int i = 0; i < 5; ++i) s.tick(clock);
    EXPECT_EQ(p->calls, 5) << "feedback every operator period";
    // the writer's value is its tick number, seen one base tick later
    EXPECT_DOUBLE_EQ(p->last.automation_torque_Nm, with_automation ? 3.0 : 0.0);
  }
}

}  // namespace
}  // namespace vmsim
