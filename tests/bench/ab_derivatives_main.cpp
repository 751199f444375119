// A/B timing of two builds of the plant's derivatives_raw in one process (tests/bench/ab_derivatives.sh),
// or of outputs_raw with the argument "outputs":
// blocks of 100 calls of A and of B alternate, so both see the same neighbours on a shared machine.
// Each side runs on its own parameter array (defaults and derived values by its own
// update_derived), because revisions may lay out their derived parameters differently.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "vmsim_model.h"

namespace vmsim::gen::plant_a {
const ModelInfo& info() noexcept;
}
namespace vmsim::gen::plant_b {
const ModelInfo& info() noexcept;
}

namespace {

using vmsim::gen::ModelInfo;

struct Side {
  const ModelInfo& info;
  std::vector<double> p, x, u, dx, y;
  bool outputs = false;  // time outputs_raw (which the runtime calls once a tick) instead
  explicit Side(const ModelInfo& m)
      : info(m),
        p(static_cast<size_t>(m.num_param_slots)),
        x(static_cast<size_t>(m.num_states)),
        u(m.default_inputs, m.default_inputs + m.num_inputs),
        dx(static_cast<size_t>(m.num_states)),
        y(static_cast<size_t>(m.num_outputs)) {
    for (int i = 0; i < m.num_params; ++i) p[static_cast<size_t>(i)] = m.params[i].default_value;
    m.update_derived(p.data());
    m.initial_states(p.data(), x.data());
  }
  void call() noexcept {
    if (outputs) info.outputs_fn(0.0, x.data(), u.data(), p.data(), y.data());
    info.derivatives(0.0, x.data(), u.data(), p.data(), dx.data());
  }
  void timed() noexcept {
    if (outputs) {
      info.outputs_fn(0.0, x.data(), u.data(), p.data(), y.data());
    } else {
      info.derivatives(0.0, x.data(), u.data(), p.data(), dx.data());
    }
  }
  void set_state(std::string_view name, double v) {
    x[index(info.states, info.num_states, "state", name)] = v;
  }
  void set_input(std::string_view name, double v) {
    u[index(info.inputs, info.num_inputs, "input", name)] = v;
  }
  static size_t index(const vmsim::gen::SignalInfo* table, int n, const char* kind, std::string_view name) {
    for (int i = 0; i < n; ++i)
      if (name == table[i].name) return static_cast<size_t>(i);
    std::fprintf(stderr, "ab_derivatives: no %s %.*s\n", kind, static_cast<int>(name.size()), name.data());
    std::exit(2);
  }
};

double worst_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    const double d = std::abs(a[i] - b[i]) / (std::abs(a[i]) + 1e-9);
    if (!(d <= worst)) worst = d;  // NaN counts as the worst
  }
  return worst;
}

double worst_difference(const Side& a, const Side& b) {
  return std::max(worst_difference(a.dx, b.dx), a.outputs ? worst_difference(a.y, b.y) : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  Side a(vmsim::gen::plant_a::info()), b(vmsim::gen::plant_b::info());
  const bool outputs = argc > 1 && std::string_view(argv[1]) == "outputs";
  if (argc > 1 && !outputs) {
    std::fprintf(stderr, "ab_derivatives: unknown argument %s (outputs: time outputs_raw)\n", argv[1]);
    return 2;
  }
  a.outputs = b.outputs = outputs;
  if (outputs && a.info.num_outputs != b.info.num_outputs) {
    std::fprintf(stderr, "ab_derivatives: the two plants have different outputs\n");
    return 2;
  }
  if (a.info.num_states != b.info.num_states || a.info.num_inputs != b.info.num_inputs) {
    std::fprintf(stderr, "ab_derivatives: the two plants have different states or inputs\n");
    return 2;
  }
  for (int i = 0; i < a.info.num_states; ++i) {
    if (std::string_view(a.info.states[i].name) != b.info.states[i].name) {
      std::fprintf(stderr, "ab_derivatives: state %d is %s in A, %s in B\n", i, a.info.states[i].name,
                   b.info.states[i].name);
      return 2;
    }
  }
  // a machine in motion: driving and steering, the arm slewing and lifting, a valve open
  for (Side* s : {&a, &b}) {
    s->set_state("vx_B_mps", 5.0);
    s->set_state("road_wheel_angle_rad", 0.05);
    s->set_state("joint_slew_rate_radps", 0.2);
    s->set_state("joint_boom_rate_radps", 0.1);
    s->set_state("valve_boom", 0.4);
    s->set_input("valve_cmd_boom", 0.4);
  }
  a.call();
  b.call();
  const double at_start = worst_difference(a, b);
  std::vector<double> ratio, ta, tb;
  using clock = std::chrono::steady_clock;
  for (int s = 0; s < 3000; ++s) {
    const auto t0 = clock::now();
    for (int i = 0; i < 100; ++i) {
      a.timed();
      asm volatile("" ::: "memory");
    }
    const auto t1 = clock::now();
    for (int i = 0; i < 100; ++i) {
      b.timed();
      asm volatile("" ::: "memory");
    }
    const auto t2 = clock::now();
    const double ns_a = std::chrono::duration<double, std::nano>(t1 - t0).count() / 100.0;
    const double ns_b = std::chrono::duration<double, std::nano>(t2 - t1).count() / 100.0;
    ratio.push_back(ns_b / ns_a);
    ta.push_back(ns_a);
    tb.push_back(ns_b);
    if (outputs) {
      a.call();
      b.call();
    }
    for (size_t i = 0; i < a.x.size(); ++i) {  // a moving state, explicit Euler, the same on both sides
      a.x[i] += 1e-4 * a.dx[i];
      b.x[i] = a.x[i];
      if (!std::isfinite(a.x[i])) {
        std::fprintf(stderr, "ab_derivatives: state %s of A turned non-finite after %d blocks\n",
                     a.info.states[i].name, s);
        return 1;
      }
    }
  }
  auto q = [](std::vector<double>& v, double f) {
    std::sort(v.begin(), v.end());
    return v[static_cast<size_t>(f * static_cast<double>(v.size() - 1))];
  };
  std::printf("A: fastest %.0f ns, median %.0f ns | B: fastest %.0f ns, median %.0f ns\n", q(ta, 0),
              q(ta, 0.5), q(tb, 0), q(tb, 0.5));
  std::printf(
      "B/A per pair of blocks (%s): p25 %.3f, median %.3f, p75 %.3f (3000 pairs); largest relative "
      "difference "
      "of the derivatives%s %.1e at the start, %.1e at the end\n",
      outputs ? "outputs_raw" : "derivatives_raw", q(ratio, 0.25), q(ratio, 0.5), q(ratio, 0.75),
      outputs ? " and outputs" : "", at_start, worst_difference(a, b));
}
