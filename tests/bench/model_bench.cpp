// Step cost of the generated models: one derivatives() call, one baked RK4 step, one outputs() call.
#include <benchmark/benchmark.h>

#include "vehicle/vehicle.h"

namespace {

namespace veh = vmsim::gen::vehicle;

veh::Model rolling_vehicle() {
  veh::Model m;
  veh::initialize(m);
  // a representative rolling state: 10 m/s with spinning wheels and a little steer
  m.X.vx_B_mps = 10.0;
  for (double* w : {&m.X.wheel_speed_fl_radps, &m.X.wheel_speed_fr_radps, &m.X.wheel_speed_rl_radps,
                    &m.X.wheel_speed_rr_radps}) {
    *w = 10.0 / m.P.tire_rolling_radius_m;
  }
  m.U.steering_wheel_angle_rad = 0.3;
  m.X.road_wheel_angle_rad = 0.015;
  return m;
}

void BM_VehicleDerivatives(benchmark::State& state) {
  veh::Model m = rolling_vehicle();
  veh::States dx;
  for (auto _ : state) {
    veh::derivatives(m, dx);
    benchmark::DoNotOptimize(dx);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_VehicleDerivatives);

void BM_VehicleRk4Step(benchmark::State& state) {
  veh::Model m = rolling_vehicle();
  for (auto _ : state) {
    veh::step(m);
    benchmark::DoNotOptimize(m.X);
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      veh::kBakedStep_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VehicleRk4Step);

void BM_VehicleOutputs(benchmark::State& state) {
  veh::Model m = rolling_vehicle();
  for (auto _ : state) {
    veh::outputs(m);
    benchmark::DoNotOptimize(m.Y);
  }
}
BENCHMARK(BM_VehicleOutputs);

}  // namespace

BENCHMARK_MAIN();
