// The logger's ring and writer thread: lossless when drained, counting drops when full.
#include "runtime/log/log_task.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "runtime/core/spsc_ring.h"
#include "runtime/sched/scheduler.h"
#include "support.h"

namespace vmsim {
namespace {

TEST(SpscRing, FifoOrderAndFullness) {
  SpscRing r(3, 2);
  const double a[2] = {1, 2}, b[2] = {3, 4};
  EXPECT_TRUE(r.push(a));
  EXPECT_TRUE(r.push(b));
  EXPECT_TRUE(r.push(a));
  EXPECT_FALSE(r.push(b)) << "full: the producer must not wait";
  EXPECT_EQ(r.front()[0], 1.0);
  r.pop();
  EXPECT_EQ(r.front()[1], 4.0);
  r.pop();
  r.pop();
  EXPECT_TRUE(r.front().empty());
  EXPECT_TRUE(r.push(b));
  EXPECT_EQ(r.size(), 1u);
}

// Writes a counter signal every tick.
class Counter final : public Task {
 public:
  std::string_view name() const noexcept override { return "counter"; }
  void declare(SignalBus& bus) override { id_ = bus.add("count", "1", "counter"); }
  void connect(const SignalBus&) override {}
  void step(TaskIo& io) noexcept override { io.write(id_, static_cast<double>(io.tick())); }

 private:
  SignalId id_ = -1;
};

TEST(LogTask, ThreadedWriterKeepsEveryRowWhenItKeepsUpAndCountsDropsOtherwise) {
  const auto dir = test::temp_dir("logtask");
  for (size_t ring : {size_t{100000}, size_t{4}}) {
    Scheduler s;
    s.add(std::make_unique<Counter>(), TaskSpec{});
    TaskSpec obs;
    auto log = std::make_unique<LogTask>("log", (dir / "l.csv").string(), std::vector<std::string>{"count"},
                                         LogTask::Writing::kThreaded, ring);
    LogTask* l = log.get();
    s.add(std::move(log), obs);
    s.connect();
    l->start();
    MonotonicClock clock;
    for (int k = 0; k < 20000; ++k) s.tick(clock);
    s.finish();
    EXPECT_EQ(l->close_outputs(true), "");
    EXPECT_EQ(static_cast<std::uint64_t>(l->rows()) + l->dropped(), 20000u);
    const std::string text = test::slurp(dir / "l.csv");
    EXPECT_EQ(text.rfind("t [s],count [1]\n", 0), 0u);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), l->rows() + 1);
    if (ring == 100000) {
      EXPECT_EQ(l->dropped(), 0u);
      EXPECT_NE(text.find(",19999\n"), std::string::npos);
    } else {
      EXPECT_GT(l->dropped(), 0u) << "a 4-row ring cannot keep up with 20000 rows pushed back to back";
    }
  }
}

TEST(LogTask, ManyThreadedLogsShareOneWriterThread) {
  const auto dir = test::temp_dir("logtask_many");
  Scheduler s;
  s.add(std::make_unique<Counter>(), TaskSpec{});
  std::vector<LogTask*> logs;
  for (int i = 0; i < 20; ++i) {
    auto log = std::make_unique<LogTask>(
        "log" + std::to_string(i), (dir / ("l" + std::to_string(i) + ".csv")).string(),
        std::vector<std::string>{"count"}, LogTask::Writing::kThreaded, 100000);
    logs.push_back(log.get());
    s.add(std::move(log), TaskSpec{});
  }
  s.connect();
  for (auto* l : logs) l->start();
  EXPECT_EQ(LogWriter::shared().threads(), 1) << "one writer thread for every log";
  MonotonicClock clock;
  for (int k = 0; k < 1000; ++k) s.tick(clock);
  s.finish();
  EXPECT_EQ(LogWriter::shared().threads(), 0) << "the writer stops with the last log";
  for (auto* l : logs) {
    EXPECT_EQ(l->close_outputs(true), "");
    EXPECT_EQ(l->rows(), 1000);
    EXPECT_EQ(l->dropped(), 0u);
  }
  nlohmann::json j;
  logs[0]->summarize(j);
  EXPECT_EQ(j["logs"][0]["complete"], true);
  EXPECT_EQ(j["logs"][0]["rows"], 1000);
}

// A log on a full device fails the run at its next tick, and counts no row as written.
TEST(LogTask, AWriteErrorFailsTheRunAndTheSummaryCountsWhatReachedTheFile) {
  for (auto writing : {LogTask::Writing::kDirect, LogTask::Writing::kThreaded}) {
    const auto dir = test::temp_dir("logtask_full");
    const auto path = (dir / "f.csv").string();
    std::filesystem::create_symlink("/dev/full", path + ".part");
    Scheduler s;
    s.add(std::make_unique<Counter>(), TaskSpec{});
    auto log = std::make_unique<LogTask>("log", path, std::vector<std::string>{"count"}, writing, 100000);
    LogTask* l = log.get();
    s.add(std::move(log), TaskSpec{});
    s.connect();
    l->start();
    MonotonicClock clock;
    bool failed = false;
    int k = 0;
    for (; k < 2000000 && !failed; ++k) {
      failed = s.tick(clock) != Scheduler::TickResult::kOk;
      if (writing == LogTask::Writing::kThreaded && k % 1000 == 0)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ASSERT_TRUE(failed) << "the run must stop at the write error";
    s.finish();
    EXPECT_NE(l->failure().find("No space left on device"), std::string::npos) << l->failure();
    EXPECT_NE(l->close_outputs(true), "");
    EXPECT_EQ(l->rows(), 0);
    nlohmann::json j;
    l->summarize(j);
    EXPECT_EQ(j["logs"][0]["complete"], false);
    EXPECT_EQ(j["logs"][0]["file"], path + ".part");
  }
}

long lines_in(const std::filesystem::path& p) {
  const std::string text = test::slurp(p);
  return static_cast<long>(std::count(text.begin(), text.end(), '\n'));
}

// Direct writing (SIL): the loop flushes once the flush interval has passed on the log's clock
// (here virtual time, advanced 1 ms per tick).
TEST(LogTask, DirectWritingFlushesOncePerFlushIntervalOfItsClock) {
  const auto dir = test::temp_dir("logtask_flush");
  const auto path = dir / "d.csv";
  VirtualClock vclock;
  Scheduler s;
  s.add(std::make_unique<Counter>(), TaskSpec{});
  LogTask::Options o;
  o.flush_interval_s = 0.25;
  o.flush_clock = &vclock;
  auto log = std::make_unique<LogTask>("log", path.string(), std::vector<std::string>{"count"},
                                       LogTask::Writing::kDirect, std::move(o));
  LogTask* l = log.get();
  s.add(std::move(log), TaskSpec{});
  s.connect();
  l->start();
  const auto part = path.string() + ".part";
  EXPECT_EQ(lines_in(part), 1) << "the header at the start";
  MonotonicClock clock;  // the scheduler's own (its timing statistics); the log reads vclock
  for (int k = 0; k < 249; ++k) {
    vclock.advance(1'000'000);
    s.tick(clock);
  }
  EXPECT_EQ(lines_in(part), 1) << "249 ms of its clock: nothing flushed yet";
  vclock.advance(1'000'000);
  s.tick(clock);
  EXPECT_EQ(lines_in(part), 1 + 250) << "at 250 ms: every row so far";
  for (int k = 0; k < 500; ++k) {
    vclock.advance(1'000'000);
    s.tick(clock);
  }
  EXPECT_EQ(lines_in(part), 1 + 750) << "two more intervals";
  s.finish();
  EXPECT_EQ(l->close_outputs(true), "");
  EXPECT_EQ(lines_in(path), 1 + 750);
}

// A clock the test moves while the writer thread reads it.
class SharedVirtualClock final : public Clock {
 public:
  std::int64_t now_ns() noexcept override { return now_.load(); }
  void sleep_until_ns(std::int64_t) noexcept override {}
  void advance(std::int64_t dt_ns) noexcept { now_ += dt_ns; }

 private:
  std::atomic<std::int64_t> now_{1'000'000'000};
};

// Threaded writing (real time): the writer thread flushes once the interval has passed on the
// log's clock, though the loop pushes no more rows.
TEST(LogTask, ThreadedWritingFlushesFromTheWriterThreadOncePerFlushInterval) {
  const auto dir = test::temp_dir("logtask_flush_threaded");
  const auto path = dir / "t.csv";
  SharedVirtualClock vclock;
  Scheduler s;
  s.add(std::make_unique<Counter>(), TaskSpec{});
  LogTask::Options o;
  o.flush_interval_s = 0.5;
  o.flush_clock = &vclock;
  auto log = std::make_unique<LogTask>("log", path.string(), std::vector<std::string>{"count"},
                                       LogTask::Writing::kThreaded, std::move(o));
  LogTask* l = log.get();
  s.add(std::move(log), TaskSpec{});
  s.connect();
  l->start();
  MonotonicClock clock;
  for (int k = 0; k < 100; ++k) s.tick(clock);
  const auto part = path.string() + ".part";
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the writer drains the ring meanwhile
  EXPECT_EQ(lines_in(part), 1) << "the interval has not passed on the log's clock: header only";
  vclock.advance(500'000'000);
  // The writer wakes every 2 ms; the bound only keeps a broken build from hanging.
  for (int i = 0; i < 5000 && lines_in(part) < 101; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_EQ(lines_in(part), 101) << "the writer thread flushed every row";
  s.finish();
  EXPECT_EQ(l->close_outputs(true), "");
  EXPECT_EQ(lines_in(path), 101);
}

}  // namespace
}  // namespace vmsim
