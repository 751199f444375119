// The loop on virtual time: absolute deadlines, wake-up latency, overrun policies, scaled real
// time, the stop flag, on-demand statistics and the real-time verdict. No wall-clock assertions.
#include "runtime/sched/loop.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "runtime/scenario/report.h"

namespace vmsim {
namespace {

constexpr std::int64_t kPeriod = 500'000;  // [ns] 2 kHz

// Costs `cost_ns` of virtual time per tick, and `spike_ns` at the ticks listed.
class Load final : public Task {
 public:
  Load(VirtualClock& c, std::int64_t cost_ns) : clock_(c), cost_(cost_ns) {}
  std::string_view name() const noexcept override { return "load"; }
  void connect(const SignalBus&) override {}
  void step(TaskIo& io) noexcept override {
    clock_.advance(cost_);
    for (auto [tick, ns] : spikes) {
      if (io.tick() == tick) clock_.advance(ns);
    }
    starts.push_back(clock_.now_ns());
  }
  std::vector<std::pair<std::uint64_t, std::int64_t>> spikes;
  std::vector<std::int64_t> starts;

 private:
  VirtualClock& clock_;
  std::int64_t cost_;
};

struct Rig {
  VirtualClock clock;
  Scheduler sched;
  Load* load;
  explicit Rig(std::int64_t cost_ns = 100'000) {
    auto l = std::make_unique<Load>(clock, cost_ns);
    load = l.get();
    load->starts.reserve(1000);
    sched.add(std::move(l), TaskSpec{});
    sched.connect();
  }
};

TEST(Loop, RealTimeKeepsAbsoluteDeadlinesAndMeasuresWakeUpLatency) {
  Rig rig;
  rig.clock.wake_latency_ns = 30'000;
  Loop loop(rig.sched, rig.clock);
  const std::int64_t t0 = rig.clock.now_ns();
  RealtimeOptions opt;
  const RunOutcome o = loop.run_realtime(100, opt);
  EXPECT_EQ(o.reason, StopReason::kCompleted);
  EXPECT_EQ(o.ticks, 100u);
  EXPECT_DOUBLE_EQ(o.sim_s, 0.05);
  const auto& s = loop.stats();
  EXPECT_EQ(s.wake_latency.count(), 100u);
  EXPECT_EQ(s.wake_latency.min_ns(), 30'000);
  EXPECT_EQ(s.wake_latency.max_ns(), 30'000);
  EXPECT_EQ(s.overruns, 0u);
  // No drift: tick k starts at t0 + (k+1) period + latency + cost, not accumulating the latency.
  EXPECT_EQ(rig.load->starts[99], t0 + 100 * kPeriod + 30'000 + 100'000);
}

TEST(Loop, ScaledRealTimeStretchesThePeriod) {
  for (double speed : {0.5, 2.0}) {
    Rig rig(0);
    Loop loop(rig.sched, rig.clock);
    const std::int64_t t0 = rig.clock.now_ns();
    RealtimeOptions opt;
    opt.speed = speed;
    loop.run_realtime(40, opt);
    EXPECT_EQ(rig.clock.now_ns() - t0, static_cast<std::int64_t>(40 * kPeriod / speed)) << speed;
  }
}

TEST(Loop, SkipPolicyResyncsToThePhaseAndCountsMissedPeriods) {
  Rig rig;
  rig.load->spikes = {{10, 1'200'000}};  // tick 10 takes 1.3 ms
  Loop loop(rig.sched, rig.clock);
  const std::int64_t t0 = rig.clock.now_ns();
  const RunOutcome o = loop.run_realtime(30, RealtimeOptions{});
  EXPECT_EQ(o.reason, StopReason::kCompleted);
  const auto& s = loop.stats();
  EXPECT_EQ(s.overruns, 1u);
  // Tick 10 started at t0 + 11 P and ended 1.3 ms later (6.8 ms), past the deadlines t0 + 12 P and
  // 13 P: the next tick runs at t0 + 14 P (phase kept), two periods skipped.
  EXPECT_EQ(s.missed_periods, 2u);
  EXPECT_EQ(rig.load->starts[11], t0 + 14 * kPeriod + 100'000);
  EXPECT_EQ(s.catchup_ticks, 0u);
  EXPECT_EQ(s.max_lateness_ns, 11 * kPeriod + 1'300'000 - 12 * kPeriod);
}

TEST(Loop, CatchUpRunsMissedTicksBackToBackWithinTheBound) {
  Rig rig;
  rig.load->spikes = {{10, 1'200'000}, {20, 5'000'000}};
  Loop loop(rig.sched, rig.clock);
  RealtimeOptions opt;
  opt.overrun = OverrunPolicy::kCatchUp;
  opt.max_catchup = 4;
  const std::int64_t t0 = rig.clock.now_ns();
  loop.run_realtime(60, opt);
  const auto& s = loop.stats();
  // Spike 1 (2 periods behind): ticks 10 and 11 end late, 11 and 12 run back to back.
  // Spike 2 (10 periods behind): 6 skipped, ticks 20..23 end late, 21..24 run back to back.
  EXPECT_EQ(s.overruns, 6u);
  EXPECT_EQ(s.catchup_ticks, 6u);
  EXPECT_EQ(rig.load->starts[11], t0 + 11 * kPeriod + 1'300'000 + 100'000);
  EXPECT_EQ(s.missed_periods, 6u);
  // Model time equals wall time again after the bursts (the schedule's phase is kept).
  EXPECT_EQ(rig.load->starts[59] % kPeriod, (t0 + 100'000) % kPeriod);
}

TEST(Loop, StopPolicyEndsTheRunAsAnOverrun) {
  Rig rig;
  rig.load->spikes = {{5, 600'000}};
  Loop loop(rig.sched, rig.clock);
  RealtimeOptions opt;
  opt.overrun = OverrunPolicy::kStop;
  const RunOutcome o = loop.run_realtime(100, opt);
  EXPECT_EQ(o.reason, StopReason::kOverrun);
  EXPECT_EQ(o.ticks, 6u);
}

TEST(Loop, StopFlagEndsAfterTheCurrentTick) {
  Rig rig;
  std::atomic<bool> stop{false};
  Loop loop(rig.sched, rig.clock, &stop);
  EXPECT_EQ(loop.run_sil(10).reason, StopReason::kCompleted);
  stop = true;
  const RunOutcome o = loop.run_sil(10);
  EXPECT_EQ(o.reason, StopReason::kSignal);
  EXPECT_EQ(o.ticks, 10u);
  EXPECT_EQ(loop.run_realtime(10, RealtimeOptions{}).reason, StopReason::kSignal);
}

TEST(Loop, SnapshotsOnDemandWhileRunning) {
  Rig rig(0);
  Loop loop(rig.sched, rig.clock);
  StatsSnapshot snap;
  EXPECT_FALSE(loop.take_snapshot(snap));
  loop.request_snapshot();
  loop.run_sil(7);
  ASSERT_TRUE(loop.take_snapshot(snap));
  EXPECT_EQ(snap.loop.ticks, 1u);  // copied at the end of the first tick after the request
  ASSERT_EQ(snap.tasks.size(), 1u);
  EXPECT_EQ(snap.tasks[0].runs, 1u);
  EXPECT_FALSE(loop.take_snapshot(snap));
}

TEST(Loop, AVerdictSaysWhetherTheRunKeptRealTime) {
  {
    Rig rig;
    rig.clock.wake_latency_ns = 30'000;
    Loop loop(rig.sched, rig.clock);
    loop.run_realtime(100, RealtimeOptions{});
    const RealtimeVerdict v = realtime_verdict(loop.stats());
    EXPECT_TRUE(v.kept);
    EXPECT_EQ(v.text, "kept: all 100 ticks ended before their next deadline (wake-up latency max 30.0 us)");
    EXPECT_EQ(loop.overruns_so_far(), 0u);
  }
  {
    // Late wake-ups alone are no overrun: the tick still ends before its next deadline.
    Rig rig;
    rig.clock.wake_latency_ns = 350'000;
    Loop loop(rig.sched, rig.clock);
    loop.run_realtime(20, RealtimeOptions{});
    EXPECT_TRUE(realtime_verdict(loop.stats()).kept);
  }
  {
    Rig rig;
    rig.load->spikes = {{10, 1'200'000}, {20, 2'000'000}};  // ticks 10 and 20 end 0.8 and 1.6 ms late
    Loop loop(rig.sched, rig.clock);
    loop.run_realtime(40, RealtimeOptions{});
    const RealtimeVerdict v = realtime_verdict(loop.stats());
    EXPECT_FALSE(v.kept);
    EXPECT_EQ(v.text,
              "NOT kept: 2 of 40 ticks overran their next deadline (5.00 %), 6 periods missed, 0 catch-up "
              "ticks, max lateness 1.600 ms");
    // What the live status line reads from another thread, here after the run.
    EXPECT_EQ(loop.overruns_so_far(), 2u);
    EXPECT_EQ(loop.max_lateness_so_far_ns(), 1'600'000);
  }
}

}  // namespace
}  // namespace vmsim
