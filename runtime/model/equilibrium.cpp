#include "runtime/model/equilibrium.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

#include "plant/plant_signals.h"

namespace vmsim {
namespace {

namespace st = gen::plant::signals::state;
namespace ix = gen::plant::signals::index;

size_t sz(int i) { return static_cast<size_t>(i); }

// Scales of the solve: unknowns and residuals in these units are of order one. Lengths and angles
// as they are (m, rad; accelerations m/s^2, rad/s^2), pressures in MPa (their rates in MPa/s).
constexpr double kPressureScale_Pa = 1e6;
constexpr double kTolerance = 1e-9;   // largest scaled residual: converged
constexpr double kAcceptable = 1e-6;  // converged to rounding when no step lowers it further
constexpr int kMaxIterations = 60;
// [rad] roll or pitch beyond which the machine has tipped (physics.md: both stay below ~0.5 rad) [A]
constexpr double kMaxTilt_rad = 0.6;
constexpr double kUnstable_1ps2 = 1e-6;  // largest eigenvalue of d(acceleration)/d(position) at a stable rest
constexpr double kFdStep = 1e-6;         // central differences, scaled units (1 um, 1 urad, 1 Pa)
// Largest change of one unknown in one Newton step, scaled units (0.1 m or rad, 5 MPa).
constexpr double kMaxStepLength = 0.1;
constexpr double kMaxStepPressure = 5.0;

bool is_pressure(const gen::SignalInfo& s) { return std::string_view(s.unit) == "Pa"; }

// A number with `digits` significant digits, as %g prints it.
std::string num(double v, int digits) {
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}

// One unknown of the Newton solve: a state and the state whose derivative is its equation.
struct Unknown {
  int state = -1;
  int residual = -1;
  double scale = 1.0;  // state units per scaled unit
  double max_step = kMaxStepLength;
};

// The damped Newton solve of the unknowns' equations on a state vector x (modified in place).
class Newton {
 public:
  Newton(ModelInstance& model, std::vector<Unknown> unknowns, EquilibriumResult& res)
      : model_(model),
        info_(model.info()),
        u_(std::move(unknowns)),
        m_(static_cast<int>(u_.size())),
        res_(res),
        J_(m_, m_) {}

  /// Solves from x; x holds the best point found. Returns "" or why it failed.
  std::string solve(std::vector<double>& x) {
    x_ = x;
    dx_.resize(x.size());
    Eigen::VectorXd y(m_), r(m_), r_try(m_), dy(m_), y_try(m_);
    for (int k = 0; k < m_; ++k) y[k] = x[sz(u_[sz(k)].state)] / u_[sz(k)].scale;
    eval(y, r);
    if (res_.iterations == 0) res_.initial_residual = max_abs(r);
    std::string why;
    for (int it = 0; finite_ && m_ > 0; ++it) {
      const double f = max_abs(r);
      if (f <= kTolerance) break;
      if (it >= kMaxIterations) {
        why = "no convergence in " + std::to_string(kMaxIterations) + " Newton iterations";
        break;
      }
      ++res_.iterations;
      jacobian(y);
      if (!finite_) break;
      const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J_);
      if (qr.rank() < m_) {
        Eigen::Index k = 0;  // the unknown with the smallest column: what the equations do not fix
        J_.colwise().norm().minCoeff(&k);
        why = std::string("the equations do not determine ") +
              info_.states[u_[static_cast<size_t>(k)].state].name + " (singular Jacobian)";
        break;
      }
      dy = qr.solve(-r);
      double shrink = 1.0;
      for (int k = 0; k < m_; ++k) shrink = std::max(shrink, std::abs(dy[k]) / u_[sz(k)].max_step);
      dy /= shrink;
      // backtracking on the squared residual norm
      const double f2 = r.squaredNorm();
      double alpha = 1.0;
      bool accepted = false;
      for (int t = 0; t < 30 && finite_; ++t, alpha *= 0.5) {
        y_try = y + alpha * dy;
        eval(y_try, r_try);
        if (finite_ && r_try.squaredNorm() < (1.0 - 1e-4 * alpha) * f2) {
          accepted = true;
          break;
        }
      }
      if (!finite_) break;
      if (!accepted) {
        if (f > kAcceptable) why = "the line search found no step that lowers the residual";
        break;
      }
      y = y_try;
      r = r_try;
      if (why = tilted(y); !why.empty()) break;
    }
    if (!finite_) why = "a derivative turned non-finite";
    eval(y, r);  // the last evaluation may have been a rejected trial
    residual_ = r;
    y_ = y;
    res_.residual = max_abs(r);
    if (why.empty() && res_.residual > kAcceptable) why = "the residual stays above " + num(kAcceptable, 6);
    apply(y, x);
    return why;
  }

  /// [1/s^2] the largest eigenvalue (real part) of the Jacobian's block of the unknowns `mech`
  /// at the solution.
  double max_eigenvalue(const std::vector<int>& mech) {
    jacobian(y_);
    const auto nm = static_cast<Eigen::Index>(mech.size());
    if (nm == 0) return -1.0;
    Eigen::MatrixXd K(nm, nm);
    for (Eigen::Index a = 0; a < nm; ++a) {
      for (Eigen::Index b = 0; b < nm; ++b)
        K(a, b) = J_(mech[static_cast<size_t>(a)], mech[static_cast<size_t>(b)]);
    }
    const Eigen::EigenSolver<Eigen::MatrixXd> es(K, false);
    return es.eigenvalues().real().maxCoeff();
  }

  /// The equation to name: the largest acceleration, unless only the supply's rate is left.
  int worst() const {
    int best = 0, best_acc = -1;
    for (int k = 0; k < m_; ++k) {
      const double v = std::abs(residual_[k]);
      if (v > std::abs(residual_[best])) best = k;
      if (!is_pressure(info_.states[u_[sz(k)].residual]) &&
          (best_acc < 0 || v > std::abs(residual_[best_acc])))
        best_acc = k;
    }
    return best_acc >= 0 && std::abs(residual_[best_acc]) > kAcceptable ? best_acc : best;
  }
  /// "3.2 rad/s^2 (the rate of joint_boom_rate_radps)".
  std::string worst_text() const {
    if (m_ == 0) return "0";
    const int k = worst();
    const std::string_view unit = info_.states[u_[sz(k)].residual].unit;
    return num(std::abs(residual_[k]), 3) +
           (unit == "Pa"    ? " MPa/s"
            : unit == "m/s" ? " m/s^2"
                            : " rad/s^2") +
           " (the rate of " + info_.states[u_[sz(k)].residual].name + ")";
  }
  const std::vector<Unknown>& unknowns() const { return u_; }

 private:
  static double max_abs(const Eigen::VectorXd& r) { return r.size() > 0 ? r.cwiseAbs().maxCoeff() : 0.0; }
  double residual_scale(int state) const {
    return is_pressure(info_.states[state]) ? kPressureScale_Pa : 1.0;
  }

  void apply(const Eigen::VectorXd& y, std::vector<double>& xs) const {
    for (int k = 0; k < m_; ++k) xs[sz(u_[sz(k)].state)] = y[k] * u_[sz(k)].scale;
  }
  void eval(const Eigen::VectorXd& y, Eigen::VectorXd& r) {
    apply(y, x_);
    model_.derivatives(model_.time(), x_.data(), dx_.data());
    ++res_.evaluations;
    for (int k = 0; k < m_; ++k) {
      const int s = u_[sz(k)].residual;
      r[k] = dx_[sz(s)] / residual_scale(s);
      if (!std::isfinite(r[k])) finite_ = false;
    }
  }
  void jacobian(const Eigen::VectorXd& at) {
    Eigen::VectorXd plus(m_), minus(m_);
    for (int k = 0; k < m_; ++k) {
      Eigen::VectorXd yp = at, ym = at;
      yp[k] += kFdStep;
      ym[k] -= kFdStep;
      eval(yp, plus);
      eval(ym, minus);
      J_.col(k) = (plus - minus) / (2.0 * kFdStep);
    }
  }
  // a chassis rolled or pitched beyond kMaxTilt_rad has tipped over: no rest to find there
  std::string tilted(const Eigen::VectorXd& y) const {
    for (int k = 0; k < m_; ++k) {
      const std::string_view name = info_.states[u_[sz(k)].state].name;
      if ((name == st::roll_rad || name == st::pitch_rad) && std::abs(y[k]) > kMaxTilt_rad)
        return std::string(name == st::roll_rad ? "the chassis rolls" : "the chassis pitches") + " beyond " +
               num(kMaxTilt_rad, 3) + " rad: the machine tips over in this pose";
    }
    return {};
  }

  ModelInstance& model_;
  const gen::ModelInfo& info_;
  std::vector<Unknown> u_;
  int m_;
  EquilibriumResult& res_;
  Eigen::MatrixXd J_;
  Eigen::VectorXd y_, residual_;
  std::vector<double> x_, dx_;
  bool finite_ = true;
};

}  // namespace

std::vector<EquilibriumRow> equilibrium_rows(const gen::ModelInfo& info) {
  std::vector<EquilibriumRow> rows;
  if (info.kind != gen::ModelKind::kContinuous) return rows;
  auto idx = [&](std::string_view name) {
    for (int i = 0; i < info.num_states; ++i) {
      if (name == info.states[i].name) return i;
    }
    return -1;
  };
  for (auto n : {st::z_W_m, st::roll_rad, st::pitch_rad, st::vz_B_mps, st::wx_B_radps, st::wy_B_radps}) {
    if (idx(n) < 0) return rows;
  }
  rows.resize(sz(info.num_states));
  for (int i = 0; i < info.num_states; ++i) rows[sz(i)].state = i;
  auto set = [&](const std::string& name, EquilibriumRole role, const std::string& residual = {}) {
    const int i = idx(name);
    if (i < 0) return;
    auto& r = rows[sz(i)];
    r.role = role;
    if (!residual.empty()) r.residual = idx(residual);
    if ((role == EquilibriumRole::kSolved || role == EquilibriumRole::kPressure) && r.residual < 0)
      r.role = EquilibriumRole::kHeld;  // its equation is not in this model
  };
  // the chassis: height, roll and pitch from the vertical, roll and pitch accelerations; its
  // horizontal position and yaw are held (on a flat road nothing horizontal acts at rest)
  set(std::string(st::z_W_m), EquilibriumRole::kSolved, std::string(st::vz_B_mps));
  set(std::string(st::roll_rad), EquilibriumRole::kSolved, std::string(st::wx_B_radps));
  set(std::string(st::pitch_rad), EquilibriumRole::kSolved, std::string(st::wy_B_radps));
  for (auto n : {st::wx_B_radps, st::wy_B_radps, st::wz_B_radps, st::vx_B_mps, st::vy_B_mps, st::vz_B_mps})
    set(std::string(n), EquilibriumRole::kZero);
  for (const std::string a : {"front", "rear"}) {
    set(a + "_axle_heave_m", EquilibriumRole::kSolved, a + "_axle_heave_rate_mps");
    set(a + "_axle_roll_rad", EquilibriumRole::kSolved, a + "_axle_roll_rate_radps");
    set(a + "_axle_heave_rate_mps", EquilibriumRole::kZero);
    set(a + "_axle_roll_rate_radps", EquilibriumRole::kZero);
  }
  // wheels at rest; the contact patches undeflected (at standstill their own equation,
  // dx_e/dt = -v* c x_e / (v* d + C), vanishes only there) and the brakes' bristles relaxed
  for (const auto w : ix::wheel) {
    const std::string W(w);
    set("wheel_speed_" + W + "_radps", EquilibriumRole::kZero);
    set("tire_defl_x_" + W + "_m", EquilibriumRole::kZero);
    set("tire_defl_y_" + W + "_m", EquilibriumRole::kZero);
    set("brake_bristle_" + W + "_rad", EquilibriumRole::kZero);
  }
  // the arm: joint angles as given, at rest, valves closed, friction bristles relaxed (friction
  // carries none of the load), the chamber pressures hold the joints
  for (const auto j : ix::joint) {
    const std::string J(j);
    set("joint_" + J + "_rate_radps", EquilibriumRole::kZero);
    set("valve_" + J, EquilibriumRole::kZero);
    set(J + "_bristle_m", EquilibriumRole::kZero);
    set(J + "_bristle_rad", EquilibriumRole::kZero);
    const int a = idx("p_A_" + J + "_Pa"), b = idx("p_B_" + J + "_Pa");
    set("p_A_" + J + "_Pa", EquilibriumRole::kPressure, "joint_" + J + "_rate_radps");
    set("p_B_" + J + "_Pa", EquilibriumRole::kPressure, "joint_" + J + "_rate_radps");
    if (a >= 0 && b >= 0) {
      rows[sz(a)].partner = b;
      rows[sz(b)].partner = a;
    }
  }
  set(std::string(st::p_supply_Pa), EquilibriumRole::kBalanced);
  return rows;
}

bool equilibrium_supported(const gen::ModelInfo& info) { return !equilibrium_rows(info).empty(); }

EquilibriumResult solve_equilibrium(ModelInstance& model, std::span<const int> held) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const gen::ModelInfo& info = model.info();
  EquilibriumResult res;
  const std::vector<EquilibriumRow> rows = equilibrium_rows(info);
  if (rows.empty()) {
    res.text = "model '" + std::string(info.name) + "' has no chassis to put at rest";
    return res;
  }
  const int n = info.num_states;
  std::vector<char> is_held(sz(n), 0);
  for (int h : held) {
    if (h >= 0 && h < n) is_held[sz(h)] = 1;
  }
  const std::vector<double> given(model.states().begin(), model.states().end());
  std::vector<double> x = given;
  for (const auto& r : rows) {
    if (r.role == EquilibriumRole::kZero && !is_held[sz(r.state)]) x[sz(r.state)] = 0.0;
  }
  // Which chamber of each actuator holds the load: A where it is the higher one as given (the
  // piston side of a cylinder the weight pushes in), the other one at chamber B's given pressure
  // (the back pressure, initial_rod_pressure_Pa); after a solve, the other way round where the
  // solved chamber ends below that back pressure (the load pulls the other way).
  std::vector<char> solve_b(sz(n), 0);  // per chamber A: 1 = chamber B is the solved one
  for (const auto& r : rows) {
    if (r.role == EquilibriumRole::kPressure && r.partner > r.state && !is_held[sz(r.state)] &&
        !is_held[sz(r.partner)]) {
      solve_b[sz(r.state)] = given[sz(r.state)] < given[sz(r.partner)];
      if (solve_b[sz(r.state)]) x[sz(r.state)] = given[sz(r.partner)];  // the unloaded side at B's pressure
    }
  }
  auto build = [&] {
    std::vector<Unknown> unknowns;
    for (const auto& r : rows) {
      if (is_held[sz(r.state)]) continue;
      const bool pressure = is_pressure(info.states[r.state]);
      Unknown u;
      u.state = r.state;
      u.scale = pressure ? kPressureScale_Pa : 1.0;
      u.max_step = pressure ? kMaxStepPressure : kMaxStepLength;
      if (r.role == EquilibriumRole::kSolved) {
        u.residual = r.residual;
      } else if (r.role == EquilibriumRole::kBalanced) {
        u.residual = r.state;
      } else if (r.role == EquilibriumRole::kPressure) {
        u.residual = r.residual;
        if (r.partner >= 0 && !is_held[sz(r.partner)]) {
          // both free: one is solved, the other keeps its given pressure
          const int a = std::min(r.state, r.partner);
          const bool this_is_b = r.state > r.partner;
          if (this_is_b != static_cast<bool>(solve_b[sz(a)])) continue;
        }
      } else {
        continue;
      }
      unknowns.push_back(u);
    }
    return unknowns;
  };

  std::string why;
  std::vector<double> solved = x;
  std::optional<Newton> newton;
  for (int pass = 0; pass < 2; ++pass) {
    newton.emplace(model, build(), res);
    why = newton->solve(solved);
    if (!why.empty()) break;
    // a flipped actuator starts the next pass from this solution, its other chamber loaded instead
    bool flipped = false;
    for (const auto& r : rows) {
      if (r.role != EquilibriumRole::kPressure || r.partner < r.state || is_held[sz(r.state)] ||
          is_held[sz(r.partner)])
        continue;
      const int s = solve_b[sz(r.state)] ? r.partner : r.state, other = s == r.state ? r.partner : r.state;
      const double back = given[sz(r.partner)];  // chamber B's given pressure
      if (solved[sz(s)] < back) {
        solve_b[sz(r.state)] = !solve_b[sz(r.state)];
        solved[sz(other)] = back + (back - solved[sz(s)]);
        solved[sz(s)] = back;
        flipped = true;
      }
    }
    if (!flipped) break;
  }
  if (why.empty()) {
    // Stable? With the joints held, the chassis' and axles' accelerations respond to their
    // positions as -M^-1 K: at a stable rest every eigenvalue is negative; a positive one is a
    // mode that runs away (balanced on two wheels, tipping).
    std::vector<int> mech;
    for (size_t k = 0; k < newton->unknowns().size(); ++k) {
      if (rows[sz(newton->unknowns()[k].state)].role == EquilibriumRole::kSolved)
        mech.push_back(static_cast<int>(k));
    }
    res.max_eigenvalue_1ps2 = newton->max_eigenvalue(mech);
    if (res.max_eigenvalue_1ps2 > kUnstable_1ps2)
      why = "the equilibrium found is unstable: a mode of the chassis grows at " +
            num(res.max_eigenvalue_1ps2, 3) + " 1/s^2; the machine tips over in this pose";
  }
  res.converged = why.empty();
  if (!newton->unknowns().empty())
    res.worst = info.states[newton->unknowns()[sz(newton->worst())].residual].name;

  // what is left at rest: every derivative but the chamber pressures' (leakage) should vanish
  std::vector<double> dx(sz(n));
  model.derivatives(model.time(), solved.data(), dx.data());
  ++res.evaluations;
  for (int i = 0; i < n; ++i) {
    const double d = std::abs(dx[sz(i)]);
    const bool pressure = is_pressure(info.states[i]);
    if (rows[sz(i)].role == EquilibriumRole::kPressure) {
      res.pressure_rate_Paps = std::max(res.pressure_rate_Paps, d);
    } else if (rows[sz(i)].role != EquilibriumRole::kBalanced &&
               (pressure ? d / kPressureScale_Pa : d) >= res.rest_residual) {
      res.rest_residual = pressure ? d / kPressureScale_Pa : d;
      res.rest_worst = info.states[i].name;
    }
  }
  res.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  const std::string residual_text = newton->worst_text();
  if (res.converged) {
    std::copy(solved.begin(), solved.end(), model.states().begin());
    model.compute_outputs();
    auto value = [&](std::string_view name) {
      const int i = model.state_index(name);
      return i < 0 ? 0.0 : solved[sz(i)];
    };
    res.text = "static equilibrium: roll " + num(value(st::roll_rad), 4) + " rad, pitch " +
               num(value(st::pitch_rad), 4) + " rad, z " + num(value(st::z_W_m), 4) + " m; " +
               std::to_string(res.iterations) + " Newton iteration(s), residual " + residual_text;
  } else {
    res.text = "no stable static equilibrium found (" + why + "): after " + std::to_string(res.iterations) +
               " Newton iteration(s) the residual is " + residual_text + ", from " +
               num(res.initial_residual, 3) + " at the given state";
  }
  return res;
}

}  // namespace vmsim
