#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

/// Fixed-step integrators for dx/dt = f(t, x): the runtime's own choice of solver per model,
/// independent of the solver baked into a generated model's step().
namespace vmsim {

/// A right-hand side f(t, x) -> dx with inputs and parameters held by the caller. Must not allocate.
class OdeRhs {
 public:
  virtual ~OdeRhs() = default;
  virtual int size() const noexcept = 0;
  virtual void derivatives(double t, const double* x, double* dx) noexcept = 0;
  /// The Jacobian d dx / d x at (t, x), row-major (jx[r * size() + c]), for a system that has one
  /// (a generated model's); false leaves the Rosenbrock method to finite differences. Must not allocate.
  virtual bool jacobian(double t, const double* x, double* jx) noexcept {
    (void)t;
    (void)x;
    (void)jx;
    return false;
  }
};

/// The fixed-step methods (Simulink's names in brackets).
enum class Method {
  kEuler,      ///< explicit Euler, order 1 (ode1)
  kHeun,       ///< Heun's method, order 2 (ode2)
  kRk3,        ///< Bogacki-Shampine, order 3 (ode3)
  kRk4,        ///< classical Runge-Kutta, order 4 (ode4)
  kDopri5,     ///< Dormand-Prince, order 5, fixed step (ode5)
  kRosenbrock  ///< linearly implicit Rosenbrock method ROS2 (order 2, L-stable): the system's Jacobian
               ///< (OdeRhs::jacobian), else one by finite differences
};

/// Parses "euler", "heun", "rk3", "rk4", "dopri5", "rosenbrock" and the Simulink names "ode1".."ode5".
std::optional<Method> parse_method(std::string_view name) noexcept;
/// The canonical lower-case name of a method.
std::string_view method_name(Method m) noexcept;
/// Classical order of accuracy.
int method_order(Method m) noexcept;
/// Derivative evaluations per step for a system of size n: Rosenbrock's two, and n more for its
/// finite-difference Jacobian unless the system has its own (`system_jacobian`, OdeRhs::jacobian).
int method_evaluations(Method m, int n, bool system_jacobian) noexcept;

/// One derivative evaluation inside a step, as Integrator::trace() reports it.
struct StageView {
  enum class Kind {
    kStage,          ///< an explicit method's stage `index` (0-based) of `count`; Rosenbrock's two stages
    kJacobianColumn  ///< Rosenbrock without the system's Jacobian: the finite-difference column of state
                     ///< `index`
  };
  Kind kind = Kind::kStage;
  int index = 0;
  int count = 0;               ///< stages of the method (explicit: the tableau's; Rosenbrock: 2)
  double t = 0.0;              ///< [s] where the derivatives were evaluated
  const double* x = nullptr;   ///< the state they were evaluated at (size() values)
  const double* dx = nullptr;  ///< the derivatives there
};

/// A fixed-step integrator for systems of one size. All workspace is allocated by the constructor;
/// step() allocates nothing and never blocks.
class Integrator {
 public:
  Integrator(Method method, int size);
  ~Integrator();
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  /// Advances x (size() values) from t to t + h in place.
  void step(OdeRhs& f, double t, double h, double* x) noexcept;

  /// step() in the same arithmetic, reporting every derivative evaluation in order to `visit`:
  /// for diagnosing a step whose result is not finite (not real-time: it may allocate).
  void trace(OdeRhs& f, double t, double h, double* x, const std::function<void(const StageView&)>& visit);

  Method method() const noexcept { return method_; }
  int size() const noexcept { return n_; }

 private:
  // The steps with a visitor called after each derivative evaluation (a no-op for step()).
  template <typename Visit>
  void step_explicit(OdeRhs& f, double t, double h, double* x, Visit&& visit);
  template <typename Visit>
  void step_rosenbrock(OdeRhs& f, double t, double h, double* x, Visit&& visit);
  template <typename Visit>
  void fd_jacobian(OdeRhs& f, double t, const double* x, Visit&& visit);

  Method method_;
  int n_;
  std::vector<double> k_;  // stages, n per stage
  std::vector<double> tmp_;
  std::vector<double> acc_;  // weighted sum of the stages
  struct Implicit;
  std::unique_ptr<Implicit> imp_;
};

}  // namespace vmsim
