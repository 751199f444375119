// The generated Jacobians (ModelInfo::jacobian: d dx / d x and d dx / d u) against Richardson-
// extrapolated central differences of the generated derivatives, for 200 random states, inputs and
// parameter sets per continuous model. An entry agrees when its error, times a typical change of
// its variable, is within 1e-6 of the largest such contribution to its row (a relative error of the
// row's sensitivity: an entry that cannot change its derivative measurably is not held to digits
// the differences cannot resolve), and the structurally zero entries are zero in the differences too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "all_models.h"

namespace {

using vmsim::gen::ModelInfo;

/// A typical change of a signal of this unit around `x0` (as the batched forms' test perturbs).
double spread(std::string_view unit, double x0) {
  if (unit == "rad") return 0.05;
  if (unit == "rad/s") return 0.5;
  if (unit == "m") return 0.005;
  if (unit == "m/s") return 1.0;
  if (unit == "Pa") return 0.1 * std::abs(x0) + 1e5;
  return 0.1 * std::abs(x0) + 0.01;
}

struct Point {
  std::vector<double> x, u, p, sx, su;  // sx, su: typical changes of each state and input
};

Point random_point(const ModelInfo& info, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Point pt;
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

/// d dx / d v_c by central differences with steps h and h/2, extrapolated (error O(h^4)).
std::vector<double> richardson(const ModelInfo& info, Point pt, bool input, int c, double h) {
  const auto n = static_cast<std::size_t>(info.num_states);
  std::vector<double> fp(n), fm(n), d1(n), d2(n);
  double& v = input ? pt.u[static_cast<std::size_t>(c)] : pt.x[static_cast<std::size_t>(c)];
  const double v0 = v;
  for (int pass = 0; pass < 2; ++pass) {
    const double step = pass == 0 ? h : 0.5 * h;
    v = v0 + step;
    info.derivatives(0.0, pt.x.data(), pt.u.data(), pt.p.data(), fp.data());
    v = v0 - step;
    info.derivatives(0.0, pt.x.data(), pt.u.data(), pt.p.data(), fm.data());
    v = v0;
    for (std::size_t r = 0; r < n; ++r) (pass == 0 ? d1 : d2)[r] = (fp[r] - fm[r]) / (2.0 * step);
  }
  for (std::size_t r = 0; r < n; ++r) d1[r] = (4.0 * d2[r] - d1[r]) / 3.0;
  return d1;
}

class Jacobian : public ::testing::TestWithParam<int> {};

TEST_P(Jacobian, AgreesWithFiniteDifferencesOn200RandomStates) {
  const ModelInfo& info = vmsim::gen::model_info(GetParam());
  if (info.kind != vmsim::gen::ModelKind::kContinuous) {
    EXPECT_EQ(info.jacobian, nullptr) << info.name << ": a discrete model has no Jacobian";
    return;
  }
  ASSERT_NE(info.jacobian, nullptr) << info.name;
  const int n = info.num_states, nu = info.num_inputs;
  std::mt19937_64 rng(20261221);
  std::vector<double> jx(static_cast<std::size_t>(n * n)), ju(static_cast<std::size_t>(n * nu));
  int bad = 0, checked = 0;
  double worst = 0.0;
  std::string report;
  for (int trial = 0; trial < 200; ++trial) {
    const Point pt = random_point(info, rng);
    info.jacobian(0.0, pt.x.data(), pt.u.data(), pt.p.data(), jx.data(), ju.data());
    // columns: the states, then the inputs; scaled entries J_rc * s_c. Each entry is compared with
    // the differences of three step sizes and held to the closest: large steps lose the digits of
    // sharp smoothings (friction's tanh near zero speed), small ones those of rounding.
    const int cols = n + nu;
    std::vector<double> an(static_cast<std::size_t>(n * cols)), scale(static_cast<std::size_t>(n), 0.0);
    std::vector<double> err(an.size(), 1e300), fd(an.size(), 0.0);
    for (int c = 0; c < cols; ++c) {
      const bool input = c >= n;
      const double s = input ? pt.su[static_cast<std::size_t>(c - n)] : pt.sx[static_cast<std::size_t>(c)];
      for (int r = 0; r < n; ++r) {
        const auto k = static_cast<std::size_t>(r * cols + c);
        an[k] =
            (input ? ju[static_cast<std::size_t>(r * nu + c - n)] : jx[static_cast<std::size_t>(r * n + c)]) *
            s;
        scale[static_cast<std::size_t>(r)] = std::max(scale[static_cast<std::size_t>(r)], std::abs(an[k]));
      }
      for (const double rel : {1e-3, 1e-4, 1e-5}) {
        const auto d = richardson(info, pt, input, input ? c - n : c, rel * s);
        for (int r = 0; r < n; ++r) {
          const auto k = static_cast<std::size_t>(r * cols + c);
          const double e = std::abs(an[k] - d[static_cast<std::size_t>(r)] * s);
          if (e < err[k]) {
            err[k] = e;
            fd[k] = d[static_cast<std::size_t>(r)] * s;
          }
        }
      }
    }
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < cols; ++c) {
        const auto k = static_cast<std::size_t>(r * cols + c);
        const double rel = err[k] / std::max(scale[static_cast<std::size_t>(r)], 1e-300);
        ++checked;
        worst = std::max(worst, std::isfinite(rel) ? rel : 1e300);
        if (!(rel <= 1e-6)) {
          if (++bad <= 5) {
            char line[320];
            const double sc =
                c < n ? pt.sx[static_cast<std::size_t>(c)] : pt.su[static_cast<std::size_t>(c - n)];
            std::snprintf(line, sizeof line,
                          "  state %d: d %s / d %s: generated %.9g, differences %.9g (%.2g of the row)\n",
                          trial, info.states[r].name, c < n ? info.states[c].name : info.inputs[c - n].name,
                          an[k] / sc, fd[k] / sc, rel);
            report += line;
          }
        }
      }
    }
  }
  EXPECT_EQ(bad, 0) << info.name << ": " << bad << " of " << checked << " entries differ (worst " << worst
                    << "):\n"
                    << report;
  std::printf("%s: %d entries of d dx/dx and d dx/du at 200 states agree; worst %.3g of the row's scale\n",
              info.name, checked, worst);
}

INSTANTIATE_TEST_SUITE_P(Models, Jacobian, ::testing::Range(0, vmsim::gen::kNumModels),
                         [](const ::testing::TestParamInfo<int>& p) {
                           return std::string(vmsim::gen::model_info(p.param).name);
                         });

}  // namespace
