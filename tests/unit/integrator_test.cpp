// One conformance suite for every fixed-step integrator: convergence order on problems with
// analytic solutions, and stability limits on stiff and oscillatory linear test problems.
#include "runtime/integrate/integrator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace vmsim {
namespace {

class FnRhs final : public OdeRhs {
 public:
  FnRhs(int n, std::function<void(double, const double*, double*)> f) : n_(n), f_(std::move(f)) {}
  int size() const noexcept override { return n_; }
  void derivatives(double t, const double* x, double* dx) noexcept override {
    ++evaluations;
    f_(t, x, dx);
  }
  long evaluations = 0;

 private:
  int n_;
  std::function<void(double, const double*, double*)> f_;
};

const Method kAll[] = {Method::kEuler, Method::kHeun,   Method::kRk3,
                       Method::kRk4,   Method::kDopri5, Method::kRosenbrock};

// Integrates from 0 to t_end with n steps.
std::vector<double> integrate(Method m, FnRhs& f, std::vector<double> x, double t_end, int n) {
  Integrator in(m, f.size());
  const double h = t_end / n;
  for (int i = 0; i < n; ++i) in.step(f, i * h, h, x.data());
  return x;
}

class IntegratorSuite : public ::testing::TestWithParam<Method> {};

// Observed order p = log2(e(h) / e(h/2)) on a nonlinear, time-dependent scalar problem:
// y' = -y^2 + cos t ... no closed form; use y' = y cos t, y(0) = 1, y = exp(sin t).
TEST_P(IntegratorSuite, ConvergenceOrderNonautonomous) {
  const Method m = GetParam();
  FnRhs f(1, [](double t, const double* x, double* dx) { dx[0] = x[0] * std::cos(t); });
  const double exact = std::exp(std::sin(2.0));
  std::vector<double> err;
  for (int n : {20, 40, 80}) err.push_back(std::abs(integrate(m, f, {1.0}, 2.0, n)[0] - exact));
  const double p1 = std::log2(err[0] / err[1]);
  const double p2 = std::log2(err[1] / err[2]);
  SCOPED_TRACE(std::string(method_name(m)) + ": errors " + std::to_string(err[0]) + " " +
               std::to_string(err[1]) + " " + std::to_string(err[2]));
  EXPECT_NEAR(p2, method_order(m), 0.25) << "p1 = " << p1;
}

// A coupled nonlinear system: the pendulum-free oscillator x'' = -x as a 2-state system.
TEST_P(IntegratorSuite, ConvergenceOrderOscillator) {
  const Method m = GetParam();
  FnRhs f(2, [](double, const double* x, double* dx) {
    dx[0] = x[1];
    dx[1] = -x[0];
  });
  std::vector<double> err;
  for (int n : {25, 50, 100}) {
    auto x = integrate(m, f, {1.0, 0.0}, 5.0, n);
    err.push_back(std::hypot(x[0] - std::cos(5.0), x[1] + std::sin(5.0)));
  }
  EXPECT_NEAR(std::log2(err[1] / err[2]), method_order(m), 0.25);
}

// Real-axis stability limit for y' = lambda y: |R(z)| <= 1 for z = h lambda in [z_min, 0].
double real_axis_limit(Method m) {
  switch (m) {
    case Method::kEuler:
      return -2.0;
    case Method::kHeun:
      return -2.0;
    case Method::kRk3:
      return -2.5127453266183286;  // root of 1 + z + z^2/2 + z^3/6 = -1
    case Method::kRk4:
      return -2.7852935634761207;  // root of the 4th-order polynomial = 1 in modulus
    case Method::kDopri5:
      return -3.3066;  // fixed-step Dormand-Prince (5th order weights)
    case Method::kRosenbrock:
      return -std::numeric_limits<double>::infinity();  // L-stable
  }
  return 0;
}

double growth(Method m, double z, int steps) {
  const double lambda = -1000.0;
  FnRhs f(1, [lambda](double, const double* x, double* dx) { dx[0] = lambda * x[0]; });
  auto x = integrate(m, f, {1.0}, steps * z / lambda, steps);
  return std::abs(x[0]);
}

TEST_P(IntegratorSuite, StiffRealAxisStabilityLimitMatchesTheory) {
  const Method m = GetParam();
  const double zlim = real_axis_limit(m);
  if (std::isinf(zlim)) {
    // L-stable: any step, and the solution decays, even at z = -1e6.
    EXPECT_LT(growth(m, -1e6, 50), 1e-6);
    EXPECT_LT(growth(m, -2.0, 50), 1e-6);
    return;
  }
  EXPECT_LT(growth(m, 0.98 * zlim, 400), 1.0) << "should be stable just inside the limit";
  EXPECT_GT(growth(m, 1.02 * zlim, 400), 1.0) << "should be unstable just outside the limit";
}

// Undamped oscillation (imaginary axis): Euler and Heun add energy at any step, RK3/RK4/DP5 do
// not below their imaginary-axis limits; the paper's "high-frequency oscillation" in a nutshell.
TEST_P(IntegratorSuite, ImaginaryAxisBehaviour) {
  const Method m = GetParam();
  const double omega = 1000.0, h = 0.5 / omega;  // omega h = 0.5
  FnRhs f(2, [omega](double, const double* x, double* dx) {
    dx[0] = omega * x[1];
    dx[1] = -omega * x[0];
  });
  auto x = integrate(m, f, {1.0, 0.0}, 2000 * h, 2000);
  const double amp = std::hypot(x[0], x[1]);
  if (m == Method::kEuler || m == Method::kHeun) {
    EXPECT_GT(amp, 1.5) << "explicit Euler and Heun must grow on the imaginary axis";
  } else {
    EXPECT_LE(amp, 1.0 + 1e-12);
  }
}

TEST_P(IntegratorSuite, EvaluationsPerStep) {
  const Method m = GetParam();
  FnRhs f(3, [](double, const double* x, double* dx) {
    for (int i = 0; i < 3; ++i) dx[i] = -x[i];
  });
  Integrator in(m, 3);
  std::vector<double> x{1, 2, 3};
  in.step(f, 0.0, 0.01, x.data());
  EXPECT_EQ(f.evaluations, method_evaluations(m, 3, false));
}

// With the system's own Jacobian, Rosenbrock evaluates the derivatives only for its two stages, and
// the step is the one it takes with the finite differences to within their error.
TEST_P(IntegratorSuite, EvaluationsPerStepWithTheSystemsJacobian) {
  const Method m = GetParam();
  static constexpr auto linear = [](double, const double* x, double* dx) {
    dx[0] = -x[0] + 0.5 * x[1];
    dx[1] = -2.0 * x[1];
    dx[2] = x[0] - 3.0 * x[2];
  };
  class Linear final : public OdeRhs {
   public:
    int size() const noexcept override { return 3; }
    void derivatives(double t, const double* x, double* dx) noexcept override {
      ++evaluations;
      linear(t, x, dx);
    }
    bool jacobian(double, const double*, double* jx) noexcept override {
      ++jacobians;
      const double j[9] = {-1.0, 0.5, 0.0, 0.0, -2.0, 0.0, 1.0, 0.0, -3.0};  // row-major
      for (int i = 0; i < 9; ++i) jx[i] = j[i];
      return true;
    }
    long evaluations = 0, jacobians = 0;
  } f;
  FnRhs g(3, linear);  // the same system, its Jacobian by finite differences
  Integrator a(m, 3), b(m, 3);
  std::vector<double> x{1, 2, 3}, y = x;
  a.step(f, 0.0, 0.1, x.data());
  b.step(g, 0.0, 0.1, y.data());
  EXPECT_EQ(f.evaluations, method_evaluations(m, 3, true));
  EXPECT_EQ(f.jacobians, m == Method::kRosenbrock ? 1 : 0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(x[static_cast<size_t>(i)], y[static_cast<size_t>(i)], 1e-7) << i;
}

// trace() is step() with every derivative evaluation reported: the same result bit for bit, and
// each evaluation seen once, in order, with the state and derivatives it used.
TEST_P(IntegratorSuite, TraceIsTheSameStepWithEachEvaluationReported) {
  const Method m = GetParam();
  FnRhs f(2, [](double t, const double* x, double* dx) {
    dx[0] = x[1] + 0.1 * t;
    dx[1] = -std::sin(x[0]);
  });
  Integrator in(m, 2);
  std::vector<double> a{0.7, -0.2}, b = a;
  in.step(f, 0.3, 0.05, a.data());
  const long plain = f.evaluations;
  std::vector<StageView> seen;
  std::vector<double> dx_ok;
  in.trace(f, 0.3, 0.05, b.data(), [&](const StageView& s) {
    seen.push_back(s);
    double d[2];
    FnRhs g(2, [](double t, const double* x, double* dx) {
      dx[0] = x[1] + 0.1 * t;
      dx[1] = -std::sin(x[0]);
    });
    g.derivatives(s.t, s.x, d);
    dx_ok.push_back(d[0] == s.dx[0] && d[1] == s.dx[1] ? 1.0 : 0.0);
  });
  EXPECT_EQ(a, b) << "trace() must advance the state exactly as step()";
  EXPECT_EQ(static_cast<long>(seen.size()), plain);
  EXPECT_EQ(f.evaluations, 2 * plain);
  for (double ok : dx_ok) EXPECT_EQ(ok, 1.0) << "each view holds the derivatives at its own state and time";
  EXPECT_EQ(seen.front().kind, StageView::Kind::kStage);
  EXPECT_EQ(seen.front().index, 0);
  EXPECT_EQ(seen.front().t, 0.3);
  EXPECT_EQ(seen.back().kind, StageView::Kind::kStage);
  EXPECT_EQ(seen.back().index, seen.back().count - 1);
  if (m == Method::kRosenbrock) {
    EXPECT_EQ(seen[1].kind, StageView::Kind::kJacobianColumn);
  }
}

INSTANTIATE_TEST_SUITE_P(AllMethods, IntegratorSuite, ::testing::ValuesIn(kAll),
                         [](const auto& p) { return std::string(method_name(p.param)); });

TEST(Integrator, ParsesNamesAndSimulinkNames) {
  EXPECT_EQ(parse_method("rk4"), Method::kRk4);
  EXPECT_EQ(parse_method("ode4"), Method::kRk4);
  EXPECT_EQ(parse_method("ode3"), Method::kRk3);
  EXPECT_EQ(parse_method("ode5"), Method::kDopri5);
  EXPECT_EQ(parse_method("rosenbrock"), Method::kRosenbrock);
  EXPECT_FALSE(parse_method("rk45").has_value());
  for (Method m : kAll) EXPECT_EQ(parse_method(method_name(m)), m);
}

TEST(Integrator, RejectsEmptySystems) { EXPECT_THROW(Integrator(Method::kRk4, 0), std::invalid_argument); }

}  // namespace
}  // namespace vmsim
