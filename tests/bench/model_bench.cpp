// Step cost of the generated models: one derivatives() call, one RK4 step (four derivative
// evaluations, the runtime integrator), the baked step() (outputs + RK4) and one outputs() call;
// and one tick of the model as a scheduler task (ModelTask) with `solver: baked` (the generated
// step_raw, its first stage shared with the outputs) against the runtime's RK4 (outputs, then
// four stages): the cost of a plant tick in a scenario. And four plant instances stepped by the
// batched forms (one call, one instance per vector lane) against four scalar calls. The generated
// Jacobians against finite differences, and the LU of a Rosenbrock step, dense and sparse.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "plant/plant.h"
#include "runtime/integrate/integrator.h"
#include "runtime/model/model_task.h"
#include "runtime/sched/scheduler.h"
#include "vehicle/vehicle.h"

namespace {

namespace veh = vmsim::gen::vehicle;
namespace pl = vmsim::gen::plant;

// A representative rolling state: 10 m/s with spinning wheels and a little steer.
template <typename M>
M rolling(double v) {
  M m;
  initialize(m);
  m.X.vx_B_mps = v;
  for (double* w : {&m.X.wheel_speed_fl_radps, &m.X.wheel_speed_fr_radps, &m.X.wheel_speed_rl_radps,
                    &m.X.wheel_speed_rr_radps}) {
    *w = v / m.P.tire_rolling_radius_m;
  }
  m.U.steering_wheel_angle_rad = 0.3;
  m.X.road_wheel_angle_rad = 0.015;
  return m;
}

veh::Model vehicle_state() { return rolling<veh::Model>(10.0); }

pl::Model plant_state() {
  pl::Model m = rolling<pl::Model>(5.0);
  m.U.valve_cmd_boom = 0.4;  // the arm moving: valves open, flows through the orifices
  m.X.valve_boom = 0.4;
  m.U.valve_cmd_slew = -0.2;
  m.X.valve_slew = -0.2;
  m.X.joint_boom_rate_radps = 0.1;
  return m;
}

template <typename Ns, typename M>
class Rhs final : public vmsim::OdeRhs {
 public:
  explicit Rhs(M& m) : m_(m) {}
  int size() const noexcept override { return Ns::kNumStates; }
  void derivatives(double t, const double* x, double* dx) noexcept override {
    Ns::derivatives_raw(t, x, reinterpret_cast<const double*>(&m_.U), reinterpret_cast<const double*>(&m_.P),
                        dx);
  }

 private:
  M& m_;
};

struct VehicleNs {
  static constexpr int kNumStates = veh::kNumStates;
  static void derivatives_raw(double t, const double* x, const double* u, const double* p,
                              double* dx) noexcept {
    veh::derivatives_raw(t, x, u, p, dx);
  }
};
struct PlantNs {
  static constexpr int kNumStates = pl::kNumStates;
  static void derivatives_raw(double t, const double* x, const double* u, const double* p,
                              double* dx) noexcept {
    pl::derivatives_raw(t, x, u, p, dx);
  }
};

template <typename M, typename S>
void derivatives_bench(benchmark::State& state, M m) {
  S dx;
  for (auto _ : state) {
    derivatives(m, dx);
    benchmark::DoNotOptimize(dx);
    benchmark::ClobberMemory();
  }
}

template <typename Ns, typename M>
void rk4_bench(benchmark::State& state, M m, double h) {
  Rhs<Ns, M> rhs(m);
  vmsim::Integrator rk4(vmsim::Method::kRk4, Ns::kNumStates);
  double* x = reinterpret_cast<double*>(&m.X);
  double t = 0.0;
  for (auto _ : state) {
    rk4.step(rhs, t, h, x);
    t += h;
    benchmark::DoNotOptimize(m.X);
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(h * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

template <typename M>
void baked_bench(benchmark::State& state, M m, double h) {
  for (auto _ : state) {
    step(m);
    benchmark::DoNotOptimize(m.X);
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(h * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

template <typename M>
void outputs_bench(benchmark::State& state, M m) {
  for (auto _ : state) {
    outputs(m);
    benchmark::DoNotOptimize(m.Y);
  }
}

// One 2 kHz tick of a scheduler running the model as its only task, started from `m`'s state
// and inputs; the same trajectory for both solvers.
template <typename M>
void task_bench(benchmark::State& state, const vmsim::gen::ModelInfo& info, const M& m, bool baked) {
  vmsim::SolverChoice solver;
  solver.baked = baked;
  vmsim::Scheduler s(2000.0);
  auto task = std::make_unique<vmsim::ModelTask>(info, solver, 0.0005);
  vmsim::ModelInstance& mi = task->model();
  const double* x = reinterpret_cast<const double*>(&m.X);
  const double* u = reinterpret_cast<const double*>(&m.U);
  std::copy(x, x + info.num_states, mi.states().begin());
  std::copy(u, u + info.num_inputs, mi.inputs().begin());
  s.add(std::move(task), vmsim::TaskSpec{});
  s.connect();
  vmsim::MonotonicClock clock;
  for (auto _ : state) {
    if (s.tick(clock) != vmsim::Scheduler::TickResult::kOk) {
      state.SkipWithError("the model failed");
      break;
    }
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(0.0005 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Four plant instances (different speeds and valve openings) in the batched forms' layout, and
// the same four as scalar arrays: one baked RK4 step each (no outputs), four scalar calls against
// one batched call. Compare with --benchmark_enable_random_interleaving=true (one process, the
// repetitions of both cases interleaved; tests/bench/batch4.sh).
struct FourPlants {
  std::vector<double> x4, u4, p4;
  double x[4][pl::kNumStates], u[4][pl::kNumInputs], p[4][pl::kNumParamSlots];
  FourPlants() : x4(4 * pl::kNumStates), u4(4 * pl::kNumInputs), p4(4 * pl::kNumParamSlots) {
    for (int k = 0; k < 4; ++k) {
      pl::Model m = rolling<pl::Model>(2.0 + 3.0 * k);
      m.U.valve_cmd_boom = m.X.valve_boom = 0.1 * k;
      m.U.valve_cmd_slew = m.X.valve_slew = -0.2 + 0.1 * k;
      const auto* xm = reinterpret_cast<const double*>(&m.X);
      const auto* um = reinterpret_cast<const double*>(&m.U);
      const auto* pm = reinterpret_cast<const double*>(&m.P);
      for (int i = 0; i < pl::kNumStates; ++i) x4[static_cast<std::size_t>(4 * i + k)] = x[k][i] = xm[i];
      for (int i = 0; i < pl::kNumInputs; ++i) u4[static_cast<std::size_t>(4 * i + k)] = u[k][i] = um[i];
      for (int i = 0; i < pl::kNumParamSlots; ++i) p4[static_cast<std::size_t>(4 * i + k)] = p[k][i] = pm[i];
    }
  }
};

void BM_PlantRk4StepScalar4(benchmark::State& state) {
  FourPlants f;
  double t = 0.0;
  for (auto _ : state) {
    for (int k = 0; k < 4; ++k) pl::step_raw(t, f.x[k], f.u[k], f.p[k], nullptr);
    t += pl::kBakedStep_s;
    benchmark::DoNotOptimize(f.x);
  }
  state.counters["instance_steps_per_s"] =
      benchmark::Counter(4.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_PlantRk4StepBatch4(benchmark::State& state) {
  FourPlants f;
  double t = 0.0;
  for (auto _ : state) {
    pl::step_batch4(t, f.x4.data(), f.u4.data(), f.p4.data(), nullptr);
    t += pl::kBakedStep_s;
    benchmark::DoNotOptimize(f.x4.data());
    benchmark::ClobberMemory();
  }
  state.counters["instance_steps_per_s"] =
      benchmark::Counter(4.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_PlantDerivativesScalar4(benchmark::State& state) {
  FourPlants f;
  double dx[4][pl::kNumStates];
  for (auto _ : state) {
    for (int k = 0; k < 4; ++k) pl::derivatives_raw(0.0, f.x[k], f.u[k], f.p[k], dx[k]);
    benchmark::DoNotOptimize(dx);
  }
}

void BM_PlantDerivativesBatch4(benchmark::State& state) {
  FourPlants f;
  std::vector<double> dx4(4 * pl::kNumStates);
  for (auto _ : state) {
    pl::derivatives_batch4(0.0, f.x4.data(), f.u4.data(), f.p4.data(), dx4.data());
    benchmark::DoNotOptimize(dx4.data());
    benchmark::ClobberMemory();
  }
}

void BM_VehicleDerivatives(benchmark::State& s) {
  derivatives_bench<veh::Model, veh::States>(s, vehicle_state());
}
void BM_VehicleRk4Step(benchmark::State& s) { rk4_bench<VehicleNs>(s, vehicle_state(), veh::kBakedStep_s); }
void BM_VehicleBakedStep(benchmark::State& s) { baked_bench(s, vehicle_state(), veh::kBakedStep_s); }
void BM_VehicleOutputs(benchmark::State& s) { outputs_bench(s, vehicle_state()); }
void BM_PlantDerivatives(benchmark::State& s) { derivatives_bench<pl::Model, pl::States>(s, plant_state()); }
void BM_PlantRk4Step(benchmark::State& s) { rk4_bench<PlantNs>(s, plant_state(), pl::kBakedStep_s); }
void BM_PlantBakedStep(benchmark::State& s) { baked_bench(s, plant_state(), pl::kBakedStep_s); }
void BM_PlantOutputs(benchmark::State& s) { outputs_bench(s, plant_state()); }
void BM_VehicleTaskBaked(benchmark::State& s) { task_bench(s, veh::info(), vehicle_state(), true); }
void BM_VehicleTaskRk4(benchmark::State& s) { task_bench(s, veh::info(), vehicle_state(), false); }
void BM_PlantTaskBaked(benchmark::State& s) { task_bench(s, pl::info(), plant_state(), true); }
void BM_PlantTaskRk4(benchmark::State& s) { task_bench(s, pl::info(), plant_state(), false); }

// The generated Jacobian d dx/dx (with d dx/du) against what Rosenbrock takes without it: one
// forward difference per state, n derivative evaluations.
template <typename M>
void jacobian_bench(benchmark::State& state, const vmsim::gen::ModelInfo& info, M m) {
  const int n = info.num_states;
  std::vector<double> jx(static_cast<std::size_t>(n * n)), ju(static_cast<std::size_t>(n * info.num_inputs));
  const auto* x = reinterpret_cast<const double*>(&m.X);
  const auto* u = reinterpret_cast<const double*>(&m.U);
  const auto* p = reinterpret_cast<const double*>(&m.P);
  for (auto _ : state) {
    info.jacobian(0.0, x, u, p, jx.data(), ju.data(), nullptr, nullptr);
    benchmark::DoNotOptimize(jx.data());
    benchmark::ClobberMemory();
  }
}
template <typename M>
void fd_jacobian_bench(benchmark::State& state, const vmsim::gen::ModelInfo& info, M m) {
  const auto n = static_cast<std::size_t>(info.num_states);
  std::vector<double> xp(n), dx(n), jx(n * n);
  const auto* x = reinterpret_cast<const double*>(&m.X);
  const auto* u = reinterpret_cast<const double*>(&m.U);
  const auto* p = reinterpret_cast<const double*>(&m.P);
  for (auto _ : state) {
    for (std::size_t j = 0; j < n; ++j) {
      std::copy(x, x + n, xp.begin());
      xp[j] += 1.4901161193847656e-8 * std::max(std::abs(x[j]), 1.0);
      info.derivatives(0.0, xp.data(), u, p, dx.data());
      for (std::size_t i = 0; i < n; ++i) jx[i * n + j] = dx[i];
    }
    benchmark::DoNotOptimize(jx.data());
    benchmark::ClobberMemory();
  }
}
void BM_VehicleJacobian(benchmark::State& s) { jacobian_bench(s, veh::info(), vehicle_state()); }
void BM_VehicleJacobianFiniteDifferences(benchmark::State& s) {
  fd_jacobian_bench(s, veh::info(), vehicle_state());
}
void BM_PlantJacobian(benchmark::State& s) { jacobian_bench(s, pl::info(), plant_state()); }
void BM_PlantJacobianFiniteDifferences(benchmark::State& s) {
  fd_jacobian_bench(s, pl::info(), plant_state());
}

// What a Rosenbrock step of the plant spends besides its Jacobian: the LU of W = I - gamma h J
// (63 x 63) as the runtime computes it (Eigen's dense PartialPivLU), against Eigen's SparseLU of
// the same matrix, its pattern analysed once outside the loop as a solver would.
Eigen::MatrixXd plant_w() {
  const auto& info = pl::info();
  const int n = info.num_states;
  pl::Model m = plant_state();
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j(n, n);
  std::vector<double> ju(static_cast<std::size_t>(n * info.num_inputs));
  info.jacobian(0.0, reinterpret_cast<const double*>(&m.X), reinterpret_cast<const double*>(&m.U),
                reinterpret_cast<const double*>(&m.P), j.data(), ju.data(), nullptr, nullptr);
  const double gamma = 1.0 + 1.0 / std::sqrt(2.0), h_s = 0.5e-3;
  Eigen::MatrixXd w = -gamma * h_s * j;
  w.diagonal().array() += 1.0;
  return w;
}
void BM_PlantRosenbrockDenseLu(benchmark::State& state) {
  const Eigen::MatrixXd w = plant_w();
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(w.rows());
  for (auto _ : state) {
    lu.compute(w);
    benchmark::DoNotOptimize(lu.matrixLU().data());
  }
}
void BM_PlantRosenbrockSparseLu(benchmark::State& state) {
  const Eigen::SparseMatrix<double> w = plant_w().sparseView();
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.analyzePattern(w);
  for (auto _ : state) {
    lu.factorize(w);
    benchmark::DoNotOptimize(lu.info());
  }
  state.counters["nonzeros"] = static_cast<double>(w.nonZeros());
}

// The machine is shared: besides mean and median, the fastest repetition is what the code costs
// when nothing else runs (run with --benchmark_repetitions=N).
double fastest(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
#define VMSIM_BENCH(f) BENCHMARK(f)->ComputeStatistics("min", fastest)

VMSIM_BENCH(BM_VehicleDerivatives);
VMSIM_BENCH(BM_VehicleRk4Step);
VMSIM_BENCH(BM_VehicleBakedStep);
VMSIM_BENCH(BM_VehicleOutputs);
VMSIM_BENCH(BM_PlantDerivatives);
VMSIM_BENCH(BM_PlantRk4Step);
VMSIM_BENCH(BM_PlantBakedStep);
VMSIM_BENCH(BM_PlantOutputs);
VMSIM_BENCH(BM_VehicleTaskBaked);
VMSIM_BENCH(BM_VehicleTaskRk4);
VMSIM_BENCH(BM_PlantTaskBaked);
VMSIM_BENCH(BM_PlantTaskRk4);
VMSIM_BENCH(BM_PlantRk4StepScalar4);
VMSIM_BENCH(BM_PlantRk4StepBatch4);
VMSIM_BENCH(BM_PlantDerivativesScalar4);
VMSIM_BENCH(BM_PlantDerivativesBatch4);
VMSIM_BENCH(BM_VehicleJacobian);
VMSIM_BENCH(BM_VehicleJacobianFiniteDifferences);
VMSIM_BENCH(BM_PlantJacobian);
VMSIM_BENCH(BM_PlantJacobianFiniteDifferences);
VMSIM_BENCH(BM_PlantRosenbrockDenseLu);
VMSIM_BENCH(BM_PlantRosenbrockSparseLu);

}  // namespace

BENCHMARK_MAIN();
