// Models as tasks: the baked-in solver is the generated step() (bit for bit, through step_raw),
// runtime solvers with sub-steps converge to it, and the non-finite guard names state, time and
// inputs.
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
  // The task calls the generated step: the same code on the same numbers, bit for bit.
  for (size_t i = 0; i < x.size(); ++i) EXPECT_EQ(x[i], xr[i]) << veh::info().states[i].name;
  // At 1 kHz the baked step runs twice per tick, and still equals the generated step.
  const auto x2 = run_task(baked, 1000.0, n / 2);
  for (size_t i = 0; i < x.size(); ++i) EXPECT_EQ(x2[i], xr[i]) << veh::info().states[i].name;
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
  for (int i = 0; i < pl::kNumStates; ++i)
    EXPECT_EQ(m->model().states()[static_cast<size_t>(i)], xr[i]) << pl::info().states[i].name;
  // The outputs on the bus are those at the start of the last step, as the generated step's Y.
  const double* yr = reinterpret_cast<const double*>(&ref.Y);
  for (int i = 0; i < pl::kNumOutputs; ++i)
    EXPECT_EQ(s.bus().read(s.bus().find(pl::info().outputs[i].name)), yr[i]) << pl::info().outputs[i].name;
  EXPECT_GT(std::abs(m->model().state("joint_boom_rad") - pl::Params{}.initial_boom_rad), 1e-3)
      << "the valve commands must move the boom";
}

// Entry points of the plant that count their calls, to see which path a ModelTask takes.
struct Calls {
  int steps = 0, steps_with_outputs = 0, derivatives = 0, outputs = 0;
};
Calls g_calls;
void counting_step(double t, double* x, const double* u, const double* p, double* y) noexcept {
  ++g_calls.steps;
  if (y != nullptr) ++g_calls.steps_with_outputs;
  gen::plant::step_raw(t, x, u, p, y);
}
void counting_derivatives(double t, const double* x, const double* u, const double* p, double* dx) noexcept {
  ++g_calls.derivatives;
  gen::plant::derivatives_raw(t, x, u, p, dx);
}
void counting_outputs(double t, const double* x, const double* u, const double* p, double* y) noexcept {
  ++g_calls.outputs;
  gen::plant::outputs_raw(t, x, u, p, y);
}

// Calls made by `ticks` ticks of a plant task at 1 kHz (two baked steps per tick).
Calls plant_task_calls(const SolverChoice& solver, int ticks) {
  static gen::ModelInfo counted = [] {
    gen::ModelInfo i = gen::plant::info();
    i.step_raw = &counting_step;
    i.derivatives = &counting_derivatives;
    i.outputs_fn = &counting_outputs;
    return i;
  }();
  Scheduler s(1000.0);
  auto t = std::make_unique<ModelTask>(counted, solver, 0.001);
  t->model().set_input("valve_cmd_boom", 0.3);
  s.add(std::move(t), TaskSpec{});
  s.connect();
  g_calls = {};
  MonotonicClock clock;
  for (int k = 0; k < ticks; ++k) EXPECT_EQ(s.tick(clock), Scheduler::TickResult::kOk);
  return g_calls;
}

TEST(ModelTask, BakedSolverCallsTheGeneratedStepAndNothingElse) {
  SolverChoice baked;
  baked.baked = true;
  const Calls b = plant_task_calls(baked, 10);
  EXPECT_EQ(b.steps, 20) << "two baked steps of 0.5 ms per 1 ms tick";
  EXPECT_EQ(b.steps_with_outputs, 10) << "the outputs at t come from the first step of each tick";
  EXPECT_EQ(b.derivatives, 0);
  EXPECT_EQ(b.outputs, 0) << "no separate outputs call: the first stage's derivatives are shared";
  SolverChoice rk4;
  rk4.substeps = 2;
  const Calls r = plant_task_calls(rk4, 10);
  EXPECT_EQ(r.steps, 0);
  EXPECT_EQ(r.derivatives, 10 * 2 * 4) << "the runtime's RK4: four stages per sub-step";
  EXPECT_EQ(r.outputs, 10);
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
  EXPECT_NE(f.find("model 'vehicle': state wz_B_radps [rad/s] was already nan at the start of the step (step "
                   "from 0.0005 s to 0.001 s, rk4, 1 substep(s)): set from outside the model"),
            std::string::npos)
      << f;
  EXPECT_NE(f.find("brake_torque_fl_Nm=1234.5"), std::string::npos) << f;
}

// A power-steering lag with a time constant of 1e-310 s: its equation alone divides by it, so the
// road-wheel angle's derivative is the first value to leave the finite numbers (in the first
// stage); every state is NaN by the end of the step, x_W_m first by index. The diagnosis must name
// the road-wheel angle, the stage and the derivatives there, for every kind of step.
std::string steering_blowup(const SolverChoice& solver, double period_s) {
  Scheduler s(1.0 / period_s);
  auto t = std::make_unique<ModelTask>(veh::info(), solver, period_s);
  ModelTask* m = t.get();
  m->model().set_param("steering_time_constant_s", 1e-310);
  m->model().set_input("steering_wheel_angle_rad", 1.0);
  s.add(std::move(t), TaskSpec{});
  s.connect();
  MonotonicClock clock;
  EXPECT_EQ(s.tick(clock), Scheduler::TickResult::kFailed);
  EXPECT_FALSE(std::isfinite(m->model().state("x_W_m"))) << "the first state by index is non-finite too";
  return m->failure();
}

TEST(ModelTask, NonFiniteGuardNamesTheStateThatWentNonFiniteFirstInTime) {
  const std::string road =
      "model 'vehicle': state road_wheel_angle_rad [rad] went non-finite first: its derivative "
      "turned inf [rad]/s in stage 1 of ";
  SolverChoice rk4;
  std::string f = steering_blowup(rk4, 0.001);
  EXPECT_EQ(f.find("state x_W_m"), std::string::npos) << f;
  EXPECT_NE(
      f.find(road +
             "4 at t = 0 s, where every state was finite (step from 0 s to 0.001 s, rk4, 1 substep(s))"),
      std::string::npos)
      << f;
  EXPECT_NE(f.find("largest finite |dx/dt| there: rear_axle_heave_rate_mps "), std::string::npos) << f;
  EXPECT_NE(f.find("inputs of that step: steering_wheel_angle_rad=1,"), std::string::npos) << f;
  EXPECT_NE(f.find("at the end of the step 37 of 37 states were non-finite (the first by index: x_W_m = "),
            std::string::npos)
      << f;

  SolverChoice baked;
  baked.baked = true;
  f = steering_blowup(baked, 0.001);
  EXPECT_NE(f.find(road + "4 of substep 1 of 2 at t = 0 s"), std::string::npos) << f;

  SolverChoice dopri{false, Method::kDopri5, 3};
  f = steering_blowup(dopri, 0.003);
  EXPECT_NE(f.find(road + "6 of substep 1 of 3 at t = 0 s"), std::string::npos) << f;

  SolverChoice ros{false, Method::kRosenbrock, 1};
  f = steering_blowup(ros, 0.001);
  EXPECT_NE(f.find(road + "2 at t = 0 s"), std::string::npos) << f;
}

TEST(ModelTask, NonFiniteGuardDiagnosesTheBakedStepToo) {
  Scheduler s(1000.0);
  SolverChoice baked;
  baked.baked = true;
  auto t = std::make_unique<ModelTask>(veh::info(), baked, 0.001);
  ModelTask* m = t.get();
  s.add(std::move(t), TaskSpec{});
  s.connect();
  MonotonicClock clock;
  EXPECT_EQ(s.tick(clock), Scheduler::TickResult::kOk);
  m->model().set_state("vx_B_mps", std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.tick(clock), Scheduler::TickResult::kFailed);
  const std::string f = m->failure();
  EXPECT_NE(
      f.find("model 'vehicle': state vx_B_mps [m/s] was already inf at the start of the step (step from "
             "0.001 s to 0.002 s, baked ode4, 2 substep(s))"),
      std::string::npos)
      << f;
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
  EXPECT_EQ(ModelTask(veh::info(), baked, 0.002).solver_name(), "baked ode4");
}

}  // namespace
}  // namespace vmsim
