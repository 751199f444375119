// The logger's ring and writer thread: lossless when drained, counting drops when full.
#include "runtime/log/log_task.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace vmsim
