#pragma once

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
};

/// The fixed-step methods (Simulink's names in brackets).
enum class Method {
  kEuler,      ///< explicit Euler, order 1 (ode1)
  kHeun,       ///< Heun's method, order 2 (ode2)
  kRk3,        ///< Bogacki-Shampine, order 3 (ode3)
  kRk4,        ///< classical Runge-Kutta, order 4 (ode4)
  kDopri5,     ///< Dormand-Prince, order 5, fixed step (ode5)
  kRosenbrock  ///< linearly implicit Rosenbrock method ROS2 (order 2, L-stable), finite-difference Jacobian
};

/// Parses "euler", "heun", "rk3", "rk4", "dopri5", "rosenbrock" and the Simulink names "ode1".."ode5".
std::optional<Method> parse_method(std::string_view name) noexcept;
/// The canonical lower-case name of a method.
std::string_view method_name(Method m) noexcept;
/// Classical order of accuracy.
int method_order(Method m) noexcept;
/// Derivative evaluations per step (for a system of size n; Rosenbrock adds n for its Jacobian).
int method_evaluations(Method m, int n) noexcept;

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

  Method method() const noexcept { return method_; }
  int size() const noexcept { return n_; }

 private:
  void step_explicit(OdeRhs& f, double t, double h, double* x) noexcept;
  void step_rosenbrock(OdeRhs& f, double t, double h, double* x) noexcept;

  Method method_;
  int n_;
  std::vector<double> k_;  // stages, n per stage
  std::vector<double> tmp_;
  std::vector<double> acc_;  // weighted sum of the stages
  struct Implicit;
  std::unique_ptr<Implicit> imp_;
};

}  // namespace vmsim
