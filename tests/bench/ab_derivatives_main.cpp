// A/B timing of two builds of the plant's derivatives_raw in one process (tests/bench/ab_derivatives.sh):
// blocks of 100 calls of A and of B alternate, so both see the same neighbours on a shared machine.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "plant/plant.h"

namespace vmsim::gen::plant_a {
void derivatives_raw(double t, const double* x, const double* u, const double* p, double* dx) noexcept;
}
namespace vmsim::gen::plant_b {
void derivatives_raw(double t, const double* x, const double* u, const double* p, double* dx) noexcept;
}

int main() {
  namespace pl = vmsim::gen::plant;
  pl::Model m;
  initialize(m);
  m.X.vx_B_mps = 5.0;
  m.U.valve_cmd_boom = 0.4;
  m.X.valve_boom = 0.4;
  m.X.joint_boom_rate_radps = 0.1;
  double* x = reinterpret_cast<double*>(&m.X);
  const double* u = reinterpret_cast<const double*>(&m.U);
  const double* p = reinterpret_cast<const double*>(&m.P);
  double dx_a[pl::kNumStates], dx_b[pl::kNumStates];
  std::vector<double> ratio, ta, tb;
  using clock = std::chrono::steady_clock;
  for (int s = 0; s < 3000; ++s) {
    const auto t0 = clock::now();
    for (int i = 0; i < 100; ++i) {
      vmsim::gen::plant_a::derivatives_raw(0.0, x, u, p, dx_a);
      asm volatile("" ::: "memory");
    }
    const auto t1 = clock::now();
    for (int i = 0; i < 100; ++i) {
      vmsim::gen::plant_b::derivatives_raw(0.0, x, u, p, dx_b);
      asm volatile("" ::: "memory");
    }
    const auto t2 = clock::now();
    const double a = std::chrono::duration<double, std::nano>(t1 - t0).count() / 100.0;
    const double b = std::chrono::duration<double, std::nano>(t2 - t1).count() / 100.0;
    ratio.push_back(b / a);
    ta.push_back(a);
    tb.push_back(b);
    for (int i = 0; i < pl::kNumStates; ++i) x[i] += 1e-4 * dx_a[i];  // a moving state, explicit Euler
  }
  double worst = 0.0;
  for (int i = 0; i < pl::kNumStates; ++i)
    worst = std::max(worst, std::abs(dx_a[i] - dx_b[i]) / (std::abs(dx_a[i]) + 1e-9));
  auto q = [](std::vector<double>& v, double f) {
    std::sort(v.begin(), v.end());
    return v[static_cast<size_t>(f * static_cast<double>(v.size() - 1))];
  };
  std::printf("A: fastest %.0f ns, median %.0f ns | B: fastest %.0f ns, median %.0f ns\n", q(ta, 0),
              q(ta, 0.5), q(tb, 0), q(tb, 0.5));
  std::printf(
      "B/A per pair of blocks: p25 %.3f, median %.3f, p75 %.3f (3000 pairs); largest relative "
      "difference of the derivatives %.1e\n",
      q(ratio, 0.25), q(ratio, 0.5), q(ratio, 0.75), worst);
}
