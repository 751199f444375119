#include "runtime/integrate/integrator.h"

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vmsim {
namespace {

// Explicit Runge-Kutta tableaus, lower-triangular a[i][j] (j < i).
struct Tableau {
  int stages;
  std::array<std::array<double, 6>, 6> a;
  std::array<double, 6> b;
  std::array<double, 6> c;
};

constexpr Tableau kEuler{1, {{}}, {1.0}, {0.0}};
constexpr Tableau kHeun{2, {{{}, {1.0}}}, {0.5, 0.5}, {0.0, 1.0}};
constexpr Tableau kBogackiShampine{
    3, {{{}, {0.5}, {0.0, 0.75}}}, {2.0 / 9.0, 1.0 / 3.0, 4.0 / 9.0}, {0.0, 0.5, 0.75}};
constexpr Tableau kClassicRk4{4,
                              {{{}, {0.5}, {0.0, 0.5}, {0.0, 0.0, 1.0}}},
                              {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0},
                              {0.0, 0.5, 0.5, 1.0}};
constexpr Tableau kDormandPrince{
    6,
    {{{},
      {1.0 / 5.0},
      {3.0 / 40.0, 9.0 / 40.0},
      {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0},
      {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0},
      {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0}}},
    {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0},
    {0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0}};

const Tableau& tableau(Method m) {
  switch (m) {
    case Method::kEuler:
      return kEuler;
    case Method::kHeun:
      return kHeun;
    case Method::kRk3:
      return kBogackiShampine;
    case Method::kRk4:
      return kClassicRk4;
    case Method::kDopri5:
      return kDormandPrince;
    case Method::kRosenbrock:
      break;
  }
  return kEuler;
}

// ROS2 (Verwer, Spee, Blom, Hundsdorfer 1999): gamma = 1 + 1/sqrt(2) makes it L-stable.
const double kRosGamma = 1.0 + 1.0 / std::sqrt(2.0);

}  // namespace

struct Integrator::Implicit {
  explicit Implicit(int n) : jac(n, n), w(n, n), lu(n), f0(n), rhs(n), k1(n), k2(n), xp(n) {}
  // row-major, as OdeRhs::jacobian writes it; the finite differences fill it too
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jac;
  Eigen::MatrixXd w;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::VectorXd f0, rhs, k1, k2, xp;
};

std::optional<Method> parse_method(std::string_view s) noexcept {
  if (s == "euler" || s == "ode1") return Method::kEuler;
  if (s == "heun" || s == "ode2") return Method::kHeun;
  if (s == "rk3" || s == "ode3") return Method::kRk3;
  if (s == "rk4" || s == "ode4") return Method::kRk4;
  if (s == "dopri5" || s == "ode5") return Method::kDopri5;
  if (s == "rosenbrock" || s == "ros2") return Method::kRosenbrock;
  return std::nullopt;
}

std::string_view method_name(Method m) noexcept {
  switch (m) {
    case Method::kEuler:
      return "euler";
    case Method::kHeun:
      return "heun";
    case Method::kRk3:
      return "rk3";
    case Method::kRk4:
      return "rk4";
    case Method::kDopri5:
      return "dopri5";
    case Method::kRosenbrock:
      return "rosenbrock";
  }
  return "?";
}

int method_order(Method m) noexcept {
  switch (m) {
    case Method::kEuler:
      return 1;
    case Method::kHeun:
      return 2;
    case Method::kRk3:
      return 3;
    case Method::kRk4:
      return 4;
    case Method::kDopri5:
      return 5;
    case Method::kRosenbrock:
      return 2;
  }
  return 0;
}

int method_evaluations(Method m, int n, bool system_jacobian) noexcept {
  if (m != Method::kRosenbrock) return tableau(m).stages;
  return system_jacobian ? 2 : 2 + n;
}

Integrator::Integrator(Method method, int size) : method_(method), n_(size) {
  if (size <= 0)
    throw std::invalid_argument("Integrator: system size must be positive, got " + std::to_string(size));
  if (method == Method::kRosenbrock) {
    imp_ = std::make_unique<Implicit>(size);
    tmp_.resize(static_cast<size_t>(size));
  } else {
    k_.resize(static_cast<size_t>(tableau(method).stages * size));
    tmp_.resize(static_cast<size_t>(size));
    acc_.resize(static_cast<size_t>(size));
  }
}

Integrator::~Integrator() = default;

namespace {
struct NoVisit {
  void operator()(const StageView&) const noexcept {}
};
}  // namespace

void Integrator::step(OdeRhs& f, double t, double h, double* x) noexcept {
  if (method_ == Method::kRosenbrock) {
    step_rosenbrock(f, t, h, x, NoVisit{});
  } else {
    step_explicit(f, t, h, x, NoVisit{});
  }
}

void Integrator::trace(OdeRhs& f, double t, double h, double* x,
                       const std::function<void(const StageView&)>& visit) {
  if (method_ == Method::kRosenbrock) {
    step_rosenbrock(f, t, h, x, visit);
  } else {
    step_explicit(f, t, h, x, visit);
  }
}

namespace {

// acc = sum over j < stages of w[j] k_j, in the order of j, skipping zero weights: the same
// rounding as the plain sum, in loops over the state index that the compiler vectorises.
void weighted_sum(const double* w, int stages, const double* k, int n, double* acc) noexcept {
  bool first = true;
  for (int j = 0; j < stages; ++j) {
    const double wj = w[j];
    if (wj == 0.0) continue;
    const double* kj = k + j * n;
    if (first) {
      for (int i = 0; i < n; ++i) acc[i] = wj * kj[i];
      first = false;
    } else {
      for (int i = 0; i < n; ++i) acc[i] += wj * kj[i];
    }
  }
  if (first)
    for (int i = 0; i < n; ++i) acc[i] = 0.0;
}

}  // namespace

template <typename Visit>
void Integrator::step_explicit(OdeRhs& f, double t, double h, double* x, Visit&& visit) {
  const Tableau& tb = tableau(method_);
  const int n = n_;
  double* k = k_.data();
  double* xs = tmp_.data();
  double* acc = acc_.data();
  for (int s = 0; s < tb.stages; ++s) {
    const double* xin = x;
    if (s > 0) {
      weighted_sum(tb.a[static_cast<size_t>(s)].data(), s, k, n, acc);
      for (int i = 0; i < n; ++i) xs[i] = x[i] + h * acc[i];
      xin = xs;
    }
    const double ts = t + tb.c[static_cast<size_t>(s)] * h;
    f.derivatives(ts, xin, k + s * n);
    visit(StageView{StageView::Kind::kStage, s, tb.stages, ts, xin, k + s * n});
  }
  weighted_sum(tb.b.data(), tb.stages, k, n, acc);
  for (int i = 0; i < n; ++i) x[i] += h * acc[i];
}

template <typename Visit>
void Integrator::fd_jacobian(OdeRhs& f, double t, const double* x, Visit&& visit) {
  Implicit& m = *imp_;
  const int n = n_;
  double* xp = m.xp.data();
  // one column per state
  for (int j = 0; j < n; ++j) {
    const double xj = x[j];
    const double eps = 1.4901161193847656e-8 * std::max(std::abs(xj), 1.0);
    for (int i = 0; i < n; ++i) xp[i] = x[i];
    xp[j] = xj + eps;
    f.derivatives(t, xp, tmp_.data());
    visit(StageView{StageView::Kind::kJacobianColumn, j, 2, t, xp, tmp_.data()});
    for (int i = 0; i < n; ++i) m.jac(i, j) = (tmp_[static_cast<size_t>(i)] - m.f0[i]) / eps;
  }
}

template <typename Visit>
void Integrator::step_rosenbrock(OdeRhs& f, double t, double h, double* x, Visit&& visit) {
  Implicit& m = *imp_;
  const int n = n_;
  double* xp = m.xp.data();
  f.derivatives(t, x, m.f0.data());
  visit(StageView{StageView::Kind::kStage, 0, 2, t, x, m.f0.data()});
  // W = I - gamma h J, from the system's (row-major) Jacobian directly, else from differences
  if (!f.jacobian(t, x, m.jac.data())) fd_jacobian(f, t, x, visit);
  m.w.noalias() = -kRosGamma * h * m.jac;
  m.w.diagonal().array() += 1.0;
  m.lu.compute(m.w);
  m.k1.noalias() = m.lu.solve(m.f0);
  for (int i = 0; i < n; ++i) xp[i] = x[i] + h * m.k1[i];
  f.derivatives(t + h, xp, m.rhs.data());
  visit(StageView{StageView::Kind::kStage, 1, 2, t + h, xp, m.rhs.data()});
  m.rhs.noalias() -= 2.0 * m.k1;
  m.k2.noalias() = m.lu.solve(m.rhs);
  for (int i = 0; i < n; ++i) x[i] += h * (1.5 * m.k1[i] + 0.5 * m.k2[i]);
}

}  // namespace vmsim
