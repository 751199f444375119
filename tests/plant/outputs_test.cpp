// outputs_raw computes the derivatives and the outputs in one function, sharing their
// subexpressions; it must give what derivatives_raw followed by outputs_dx_raw gives (the baked
// step() takes that path), up to rounding.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "plant/plant.h"
#include "vehicle/vehicle.h"
#include "vmsim_model.h"

namespace {

using vmsim::gen::ModelInfo;

struct Worst {
  double rel = 0.0;
  int output = -1;
};

// Random states about the initial one: every state moved by up to 5 % of its magnitude plus
// `spread`, so that wheels spin, joints swing and valves open.
Worst compare(const ModelInfo& info, double spread, int samples) {
  std::vector<double> p(static_cast<size_t>(info.num_param_slots));
  for (int i = 0; i < info.num_params; ++i) p[static_cast<size_t>(i)] = info.params[i].default_value;
  info.update_derived(p.data());
  std::vector<double> x0(static_cast<size_t>(info.num_states)), x(x0.size()), dx(x0.size());
  info.initial_states(p.data(), x0.data());
  const std::vector<double> u(info.default_inputs, info.default_inputs + info.num_inputs);
  const size_t ny = static_cast<size_t>(info.num_outputs);
  std::vector<std::vector<double>> one(static_cast<size_t>(samples)), two(one.size());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (size_t s = 0; s < one.size(); ++s) {
    for (size_t i = 0; i < x.size(); ++i) x[i] = x0[i] * (1.0 + 0.05 * d(rng)) + spread * d(rng);
    one[s].resize(ny);
    two[s].resize(ny);
    info.outputs_fn(0.0, x.data(), u.data(), p.data(), one[s].data());
    info.derivatives(0.0, x.data(), u.data(), p.data(), dx.data());
    info.outputs_dx(0.0, x.data(), u.data(), p.data(), dx.data(), two[s].data());
  }
  Worst w;
  for (size_t k = 0; k < ny; ++k) {
    double scale = 0.0;  // the output's typical magnitude over the samples
    for (const auto& y : two) scale = std::max(scale, std::abs(y[k]));
    for (size_t s = 0; s < one.size(); ++s) {
      const double e = std::abs(one[s][k] - two[s][k]) / (scale + 1e-300);
      if (!(e <= w.rel)) w = {e, static_cast<int>(k)};  // NaN counts as the worst
    }
  }
  return w;
}

TEST(OutputsInOneFunction, AgreeWithTheDerivativesThenTheOutputs) {
  for (const ModelInfo* info : {&vmsim::gen::plant::info(), &vmsim::gen::vehicle::info()}) {
    const Worst w = compare(*info, 0.01, 200);
    ASSERT_GE(w.output, 0) << info->name;
    std::printf(
        "%s: worst difference of outputs_raw from derivatives_raw + outputs_dx_raw %.1e of the "
        "output's largest value (%s), 200 random states\n",
        info->name, w.rel, info->outputs[w.output].name);
    EXPECT_LT(w.rel, 1e-9) << info->name << ": output " << info->outputs[w.output].name;
  }
}

}  // namespace
