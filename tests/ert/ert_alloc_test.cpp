// The adapter's real-time path allocates nothing: every fixture shape (split output/update with
// ode4 and sub-steps, multitasking rates, reusable instance, custom prototype, C++ class bridge) runs
// in a scheduler while the allocation counter of tests/support is armed on this thread.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "runtime/ert/ert_task.h"
#include "runtime/sched/scheduler.h"
#include "tests/support/alloc_counter.h"

namespace vmsim::ert {
namespace {

std::unique_ptr<ErtTask> task(const std::string& fixture, double period_s) {
  auto m = std::make_unique<ErtModel>(load_config(std::string(VMSIM_ERT_FIXTURES) + "/" + fixture + ".yaml"));
  auto t = std::make_unique<ErtTask>(std::move(m), fixture, "", period_s);
  t->hold_input(fixture == "gain" ? "gain_u" : t->model().config().inputs.fields[0].signal, 1.0);
  return t;
}

TEST(ErtRealtime, StepsAllocateNothing) {
  Scheduler s(2000.0);
  s.add(task("msd_250us", 0.0005), {1, 0.0, 0});
  s.add(task("mr", 0.0005), {1, 0.0, 0});
  s.add(task("lag", 0.001), {2, 0.0, 0});
  s.add(task("gain", 0.0005), {1, 0.0, 0});
  s.add(task("integ", 0.0005), {1, 0.0, 0});
  s.connect();
  for (int i = 0; i < s.size(); ++i) s.task(i).start();
  VirtualClock clock;
  long allocations = 0;
  {
    test::Counting counting;
    for (int k = 0; k < 4000; ++k) ASSERT_EQ(s.tick(clock), Scheduler::TickResult::kOk);
    allocations = counting.allocations();
  }
  EXPECT_EQ(allocations, 0) << (test::counts_malloc() ? "operator new and malloc" : "operator new")
                            << " counted";
  EXPECT_NEAR(s.bus().read(s.bus().find("mr_integral")), 4000 * 0.0005 - 0.0005, 1e-9);
  s.finish();
}

}  // namespace
}  // namespace vmsim::ert
