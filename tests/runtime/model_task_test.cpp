// Models as tasks: the baked-in solver reproduces the generated step(), runtime solvers with
// sub-steps converge to it, and the non-finite guard names state, time and inputs.
#include "runtime/model/model_task.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "arm_controller/arm_controller.h"
#include "plant/plant.h"
#include "runtime/sched/scheduler.h"
#include "vehicle/vehicle.h"

namespace vmsim {
namespace {

namespace veh = gen::vehicle;

void drive_inputs(std::span<double> u) {
  u[0] = 0.3;    // steering_wheel_angle_rad
  u[3] = 900.0;  // drive_torque_rl_Nm
  u[4] = 900.0;  // drive_torque_rr_Nm
}

// Runs a ModelTask for n ticks at `hz` and returns its states.
std::vector<double> run_task(const SolverChoice& solver, double hz, int n) {
  Scheduler s(hz);
  auto t = std::make_unique<ModelTask>(veh::info(), solver, 1.0 / hz);
  ModelTask* m = t.get();
  drive_inputs(m->model().inputs());
  s.add(std::move(t), TaskSpec{});
  s.connect();
  MonotonicClock clock;
  for (int k = 0; k < n; ++k) EXPECT_EQ(s.tick(clock), Scheduler::TickResult::kOk);
  const auto x = m->model().states();
  return {x.begin(), x.end()};
}

TEST(ModelTask, BakedSolverReproducesTheGeneratedStep) {
  veh::Model ref;
  veh::initialize(ref);
  drive_inputs({&ref.U.steering_wheel_angle_rad, 15});
  const int n = 4000;  // 2 s
  for (int k = 0; k < n; ++k) veh::step(ref);
  ASSERT_EQ(ref.error_status, nullptr);
  SolverChoice baked;
  baked.baked = true;
  const auto x = run_task(baked, 2000.0, n);
  const double* xr = &ref.X.x_W_m;
  double worst = 0.0;
  for (size_t i = 0; i < x.size(); ++i)
    worst = std::max(worst, std::abs(x[i] - xr[i]) / (1.0 + std::abs(xr[i])));
  // Equal up to rounding: generated code may be built with FMA contraction, the runtime without.
  EXPECT_LT(worst, 1e-12) << "baked mode must be the generated ode4 at 0.5 ms";
  // At 1 kHz the baked step runs twice per tick, and still equals the generated step.
  const auto x2 = run_task(baked, 1000.0, n / 2);
  for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x2[i], xr[i], 1e-9 * (1.0 + std::abs(xr[i]))) << i;
  EXPECT_GT(std::abs(ref.X.x_W_m), 0.1) << "the test drive must move the truck";
}

TEST(ModelTask, BakedSolverReproducesTheCoupledPlantsGeneratedStep) {
  namespace pl = gen::plant;
  pl::Model ref;
  pl::initialize(ref);
  ref.U.valve_cmd_boom = 0.4;
  ref.U.valve_cmd_slew = -0.3;
  const int n = 1000;
  for (int k = 0; k < n; ++k) pl::step(ref);
  ASSERT_EQ(ref.error_status, nullptr);
  Scheduler s(2000.0);
  SolverChoice baked;
  baked.baked = true;
  auto t = std::make_unique<ModelTask>(pl::info(), baked, 0.0005);
  ModelTask* m = t.get();
  m->model().set_input("valve_cmd_boom", 0.4);
  m->model().set_input("valve_cmd_slew", -0.3);
  s.add(std::move(t), TaskSpec{});
  s.connect();
  MonotonicClock clock;
  for (int k = 0; k < n; ++k) ASSERT_EQ(s.tick(clock), Scheduler::TickResult::kOk);
  const double* xr = reinterpret_cast<const double*>(&ref.X);
  double worst = 0.0;
  for (int i = 0; i < pl::kNumStates; ++i) {
    const double x = m->model().states()[static_cast<size_t>(i)];
    worst = std::max(worst, std::abs(x - xr[i]) / (1.0 + std::abs(xr[i])));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(std::abs(m->model().state("joint_boom_rad") - pl::Params{}.initial_boom_rad), 1e-3)
      << "the valve commands must move the boom";
}

TEST(ModelTask, SubstepsConvergeToTheReference) {
  veh::Model ref;
  veh::initialize(ref);
  drive_inputs({&ref.U.steering_wheel_angle_rad, 15});
  for (int k = 0; k < 2000; ++k) veh::step(ref);
  auto err = [&](Method m, int sub) {
    SolverChoice c;
    c.method = m;
    c.substeps = sub;
    const auto x = run_task(c, 200.0, 200);  // 1 s at 200 Hz
    return std::abs(x[0] - ref.X.x_W_m);
  };
  // Heun (order 2): 4x the sub-steps, about 16x smaller error.
  const double e1 = err(Method::kHeun, 10), e4 = err(Method::kHeun, 40);
  EXPECT_LT(e4, e1 / 8) << e1 << " " << e4;
}

TEST(ModelTask, NonFiniteGuardDiagnosesStateTimeAndInputs) {
  Scheduler s(2000.0);
  SolverChoice c;
  auto t = std::make_unique<ModelTask>(veh::info(), c, 0.0005);
  ModelTask* m = t.get();
  m->model().inputs()[5] = 1234.5;  // brake_torque_fl_Nm
  s.add(std::move(t), TaskSpec{});
  s.connect();
  MonotonicClock clock;
  EXPECT_EQ(s.tick(clock), Scheduler::TickResult::kOk);
  m->model().set_state("wz_B_radps", std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(s.tick(clock), Scheduler::TickResult::kFailed);
  const std::string f = m->failure();
  EXPECT_NE(f.find("model 'vehicle': state "), std::string::npos) << f;
  EXPECT_NE(f.find("nan at t = 0.001 s (step from 0.0005 s, rk4, 1 substep(s))"), std::string::npos) << f;
  EXPECT_NE(f.find("brake_torque_fl_Nm=1234.5"), std::string::npos) << f;
}

TEST(ModelTask, DiscreteModelsUpdateOncePerSampleLikeTheirGeneratedStep) {
  namespace ac = gen::arm_controller;
  ac::Model ref;
  ac::initialize(ref);
  ref.U.cmd_reach_mps = 0.2;
  ref.U.cmd_slew_radps = -0.1;
  for (int k = 0; k < 300; ++k) ac::step(ref);
  Scheduler s(2000.0);
  TaskSpec spec;
  spec.divisor = 2;  // 1 kHz: the controller's sample time
  auto t = std::make_unique<ModelTask>(ac::info(), SolverChoice{}, 0.001);
  ModelTask* m = t.get();
  EXPECT_TRUE(m->discrete());
  EXPECT_EQ(m->solver_name(), "discrete");
  m->model().set_input("cmd_reach_mps", 0.2);
  m->model().set_input("cmd_slew_radps", -0.1);
  s.add(std::move(t), spec);
  s.connect();
  MonotonicClock clock;
  for (int k = 0; k < 600; ++k) ASSERT_EQ(s.tick(clock), Scheduler::TickResult::kOk);
  const double* xr = reinterpret_cast<const double*>(&ref.X);
  for (int i = 0; i < ac::kNumStates; ++i) EXPECT_EQ(m->model().states()[static_cast<size_t>(i)], xr[i]) << i;
  EXPECT_THROW(ModelTask(ac::info(), SolverChoice{}, 0.0005), std::invalid_argument)
      << "a discrete model runs at its own sample time";
}

TEST(ModelTask, BakedStepMustDivideThePeriod) {
  SolverChoice baked;
  baked.baked = true;
  EXPECT_THROW(ModelTask(veh::info(), baked, 0.0003), std::invalid_argument);
  EXPECT_EQ(ModelTask(veh::info(), baked, 0.002).substeps(), 4);
}

}  // namespace
}  // namespace vmsim
