// ModelTasks of four scenario instances advanced together by a BatchGroup (the models' batched
// forms) against the same four tasks run alone: every tick's states and outputs equal bit for bit,
// for the baked solver and the runtime's explicit ones; a lane that fails fails alone, with the
// diagnosis of its run alone, and the others go on unchanged.
#include "runtime/model/batch_group.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "plant/plant.h"
#include "runtime/model/model_task.h"
#include "runtime/sched/scheduler.h"
#include "vehicle/vehicle.h"

namespace vmsim {
namespace {

/// Writes `cmd.<input>` = amplitude * sin(omega t) for the scenario's driven inputs: each lane
/// its own amplitude, so the lanes' inputs differ and come through their own buses.
class Driver final : public Task {
 public:
  Driver(std::vector<std::string> inputs, double amplitude)
      : inputs_(std::move(inputs)), amplitude_(amplitude) {}
  std::string_view name() const noexcept override { return "driver"; }
  void declare(SignalBus& bus) override {
    for (const auto& in : inputs_) ids_.push_back(bus.add("cmd." + in, "", "driver"));
  }
  void connect(const SignalBus&) override {}
  void step(TaskIo& io) noexcept override {
    for (size_t i = 0; i < ids_.size(); ++i)
      io.write(ids_[i], amplitude_ * std::sin((3.0 + static_cast<double>(i)) * io.t_s()));
  }

 private:
  std::vector<std::string> inputs_;
  std::vector<SignalId> ids_;
  double amplitude_;
};

/// One scenario instance: a scheduler with the driver and the model task.
struct Lane {
  std::unique_ptr<Scheduler> sched;
  ModelTask* model = nullptr;
  Scheduler::TickResult last = Scheduler::TickResult::kOk;
};

Lane make_lane(const gen::ModelInfo& info, const SolverChoice& solver, int k, double param_scale) {
  Lane l;
  l.sched = std::make_unique<Scheduler>(2000.0);
  const bool plant = std::string(info.name) == "plant";
  const std::vector<std::string> driven =
      plant ? std::vector<std::string>{"steering_wheel_angle_rad", "valve_cmd_boom", "valve_cmd_slew"}
            : std::vector<std::string>{"steering_wheel_angle_rad"};
  auto task = std::make_unique<ModelTask>(info, solver, 0.0005);
  l.model = task.get();
  ModelInstance& m = task->model();
  m.params()[0] *= param_scale;  // each lane its own parameters
  m.params_changed();
  m.reset();
  m.inputs()[3] = m.inputs()[4] = 300.0 + 100.0 * k;  // drive torques (held)
  l.sched->add(std::make_unique<Driver>(driven, 0.1 + 0.05 * k), TaskSpec{});
  l.sched->add(std::move(task), TaskSpec{});
  l.sched->connect();
  return l;
}

bool bits_equal(std::span<const double> a, std::span<const double> b) {
  for (size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  return true;
}

/// Four lanes batched and the same four alone, `ticks` ticks; returns the number of tick-lane pairs
/// whose states or outputs differ.
int compare_runs(const gen::ModelInfo& info, const SolverChoice& solver, int ticks,
                 double blowup_lane2 = 1.0) {
  std::vector<Lane> alone, batched;
  for (int k = 0; k < 4; ++k) {
    const double scale = (k == 2 ? blowup_lane2 : 1.0) * (1.0 + 0.01 * k);
    alone.push_back(make_lane(info, solver, k, scale));
    batched.push_back(make_lane(info, solver, k, scale));
  }
  BatchGroup group({batched[0].model, batched[1].model, batched[2].model, batched[3].model});
  VirtualClock clock;
  int differ = 0;
  for (int n = 0; n < ticks; ++n) {
    for (int k = 0; k < 4; ++k) {
      Lane& a = alone[static_cast<size_t>(k)];
      Lane& b = batched[static_cast<size_t>(k)];
      if (a.last != Scheduler::TickResult::kOk) continue;
      a.last = a.sched->tick(clock);
      b.last = b.sched->tick(clock);
      EXPECT_EQ(a.last, b.last) << "lane " << k << ", tick " << n;
      if (b.last != Scheduler::TickResult::kOk) {
        group.deactivate(k);
        EXPECT_EQ(a.model->failure(), b.model->failure()) << "lane " << k;
      }
      if (!bits_equal(a.model->model().states(), b.model->model().states()) ||
          !bits_equal(a.model->model().outputs(), b.model->model().outputs()))
        ++differ;
    }
  }
  return differ;
}

TEST(BatchGroup, FourLanesEqualFourRunsAloneForEverySolver) {
  for (const gen::ModelInfo* info : {&gen::plant::info(), &gen::vehicle::info()}) {
    for (const SolverChoice& solver :
         {SolverChoice{true, Method::kRk4, 1}, SolverChoice{false, Method::kRk4, 1},
          SolverChoice{false, Method::kRk4, 2}, SolverChoice{false, Method::kHeun, 1},
          SolverChoice{false, Method::kDopri5, 1}}) {
      SCOPED_TRACE(std::string(info->name) +
                   (solver.baked ? " baked" : " " + std::string(method_name(solver.method))) + " x" +
                   std::to_string(solver.substeps));
      EXPECT_EQ(compare_runs(*info, solver, 400), 0);
    }
  }
}

TEST(BatchGroup, AFailingLaneFailsAloneAndTheOthersGoOn) {
  // lane 2's first parameter a million times too large: its states turn non-finite
  std::vector<Lane> alone;
  const SolverChoice rk4{false, Method::kRk4, 1};
  Lane probe = make_lane(gen::vehicle::info(), rk4, 2, 1e6 * 1.02);
  VirtualClock clock;
  int failed_at = -1;
  for (int n = 0; n < 2000 && failed_at < 0; ++n)
    if (probe.sched->tick(clock) != Scheduler::TickResult::kOk) failed_at = n;
  ASSERT_GE(failed_at, 0) << "the recipe for a failing lane no longer fails: choose another";
  EXPECT_FALSE(probe.model->failure().empty());
  EXPECT_EQ(compare_runs(gen::vehicle::info(), rk4, failed_at + 200, 1e6), 0);
}

TEST(BatchGroup, LanesOutOfLockstepStillEqualTheirRunsAlone) {
  const SolverChoice rk4{false, Method::kRk4, 1};
  std::vector<Lane> alone, batched;
  for (int k = 0; k < 2; ++k) {
    alone.push_back(make_lane(gen::vehicle::info(), rk4, k, 1.0 + 0.01 * k));
    batched.push_back(make_lane(gen::vehicle::info(), rk4, k, 1.0 + 0.01 * k));
  }
  BatchGroup group({batched[0].model, batched[1].model});
  VirtualClock clock;
  // lane 1 runs three ticks ahead, then lane 0 catches up, then both in lockstep
  const int order[] = {1, 1, 1, 0, 0, 0, 0, 1, 0, 1, 0, 1};
  for (int k : order) {
    ASSERT_EQ(alone[static_cast<size_t>(k)].sched->tick(clock), Scheduler::TickResult::kOk);
    ASSERT_EQ(batched[static_cast<size_t>(k)].sched->tick(clock), Scheduler::TickResult::kOk);
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(bits_equal(alone[static_cast<size_t>(k)].model->model().states(),
                           batched[static_cast<size_t>(k)].model->model().states()))
        << "lane " << k;
  }
}

TEST(BatchGroup, RefusesTasksThatCannotShareABatch) {
  Lane a = make_lane(gen::vehicle::info(), SolverChoice{false, Method::kRk4, 1}, 0, 1.0);
  Lane b = make_lane(gen::vehicle::info(), SolverChoice{false, Method::kRk4, 2}, 1, 1.0);
  Lane c = make_lane(gen::plant::info(), SolverChoice{false, Method::kRk4, 1}, 2, 1.0);
  Lane r = make_lane(gen::vehicle::info(), SolverChoice{false, Method::kRosenbrock, 1}, 3, 1.0);
  EXPECT_THROW(BatchGroup({a.model, b.model}), std::invalid_argument);
  EXPECT_THROW(BatchGroup({a.model, c.model}), std::invalid_argument);
  EXPECT_THROW(BatchGroup({r.model}), std::invalid_argument);
  EXPECT_FALSE(BatchGroup::compatible(*r.model, *r.model));
  EXPECT_TRUE(BatchGroup::compatible(*a.model, *a.model));
}

}  // namespace
}  // namespace vmsim
