#pragma once

// A random operating point of a generated model, for the tests that compare its forms (batched
// against scalar, the generated Jacobians against differences): parameters within 2 % of their
// defaults (where admitted), and states and inputs moved from the initial state and the default
// inputs by up to a typical change of their unit.
#include <cmath>
#include <cstddef>
#include <random>
#include <string_view>
#include <vector>

#include "vmsim_model.h"

namespace vmsim::test {

/// A typical change of a signal of this unit around `x0`.
inline double spread(std::string_view unit, double x0) {
  if (unit == "rad") return 0.05;
  if (unit == "rad/s") return 0.5;
  if (unit == "m") return 0.005;
  if (unit == "m/s") return 1.0;
  if (unit == "Pa") return 0.1 * std::abs(x0) + 1e5;
  return 0.1 * std::abs(x0) + 0.01;
}

struct RandomPoint {
  std::vector<double> x, u, p;  ///< states, inputs, parameter slots (derived values included)
  std::vector<double> sx, su;   ///< the typical change of each state and input
};

inline RandomPoint random_point(const gen::ModelInfo& info, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  RandomPoint pt;
  pt.p.resize(static_cast<std::size_t>(info.num_param_slots));
  pt.x.resize(static_cast<std::size_t>(info.num_states));
  for (int i = 0; i < info.num_params; ++i) {
    const double d = info.params[i].default_value;
    const double v = d * (1.0 + 0.02 * uni(rng));
    pt.p[static_cast<std::size_t>(i)] = info.params[i].admits(v) ? v : d;
  }
  info.update_derived(pt.p.data());
  info.initial_states(pt.p.data(), pt.x.data());
  for (int i = 0; i < info.num_states; ++i) {
    double& x = pt.x[static_cast<std::size_t>(i)];
    pt.sx.push_back(spread(info.states[i].unit, x));
    x += pt.sx.back() * uni(rng);
  }
  for (int i = 0; i < info.num_inputs; ++i) {
    const double u0 = info.default_inputs[i];
    pt.su.push_back(spread(info.inputs[i].unit, u0));
    pt.u.push_back(u0 + pt.su.back() * uni(rng));
  }
  return pt;
}

}  // namespace vmsim::test
