#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "runtime/integrate/integrator.h"
#include "vmsim_model.h"

/// The FMU side of vmsim's FMI export: one instance of a generated model behind the FMI 2.0 and
/// 3.0 C functions (fmi2_api.cpp, fmi3_api.cpp), independent of the FMI version. Everything is
/// allocated when the instance is created (the integrator when initialisation ends); stepping,
/// derivatives, outputs and get/set of values allocate nothing. No exception leaves it.
namespace vmsim::fmi {

enum class Status { kOk, kWarning, kDiscard, kError, kFatal };
enum class Interface { kModelExchange, kCoSimulation };
enum class Mode {
  kInstantiated,
  kConfiguration,
  kInitialization,
  kStep,
  kEvent,
  kContinuous,
  kTerminated,
  kFailed
};

/// The importer's logger: status, category ("logStatusError", "logStatusWarning", "logAll"), message.
using LogFn = void (*)(void* self, Status status, const char* category, const char* message);

/// The model of this FMU binary (defined per model by the build: fmu_model.cpp.in).
const gen::ModelInfo& fmu_model() noexcept;

class FmuCore final : public OdeRhs {
 public:
  FmuCore(const gen::ModelInfo& m, Interface iface, const char* instance_name, LogFn log_fn, void* log_self,
          bool logging_on);
  FmuCore(const FmuCore&) = delete;
  FmuCore& operator=(const FmuCore&) = delete;

  const gen::ModelInfo& model() const noexcept { return *m_; }
  Interface interface_type() const noexcept { return iface_; }
  Mode mode() const noexcept { return mode_; }
  bool continuous() const noexcept { return m_->kind == gen::ModelKind::kContinuous; }
  double time() const noexcept { return d_.t; }
  void set_logging(bool on) noexcept { logging_on_ = on; }

  // ---- life cycle
  Status enter_configuration() noexcept;
  Status exit_configuration() noexcept;
  Status enter_initialization(double start_time_s) noexcept;
  Status exit_initialization() noexcept;
  Status enter_event_mode() noexcept;
  Status enter_continuous_mode() noexcept;
  Status enter_step_mode() noexcept;
  Status terminate() noexcept;
  Status reset() noexcept;

  // ---- values by value reference (runtime/fmi/layout.h)
  Status get_float64(const std::uint32_t* vr, std::size_t n, double* v) noexcept;
  Status set_float64(const std::uint32_t* vr, std::size_t n, const double* v) noexcept;
  /// The enumeration "Solver" (structural, Co-Simulation only): 1-based index into kSolverNames.
  Status get_int(const std::uint32_t* vr, std::size_t n, std::int64_t* v) noexcept;
  Status set_int(const std::uint32_t* vr, std::size_t n, const std::int64_t* v) noexcept;
  /// Refuses access through a type the FMU has no variable of (Boolean, String, Binary ...).
  Status no_variables_of_type(const char* function, const std::uint32_t* vr, std::size_t n) noexcept;

  // ---- Co-Simulation
  /// Advances from `t_s` by `h_s`: continuous models with the solver at steps of at most the
  /// structural step (as many equal sub-steps as fit), discrete models through every sample hit in
  /// [t_s, t_s + h_s). Inputs are held over the step.
  Status do_step(double t_s, double h_s) noexcept;

  // ---- Model Exchange
  std::size_t num_continuous_states() const noexcept {
    return continuous() ? static_cast<std::size_t>(m_->num_states) : 0;
  }
  Status set_time(double t_s) noexcept;
  Status set_continuous_states(const double* x, std::size_t n) noexcept;
  Status get_continuous_states(double* x, std::size_t n) noexcept;
  Status get_derivatives(double* dx, std::size_t n) noexcept;
  Status get_nominals(double* v, std::size_t n) noexcept;
  Status get_event_indicators(double* z, std::size_t n) noexcept;
  /// Event mode: a discrete model's sample hit due at the current time latches the outputs and
  /// updates the states; reports the next sample hit as the next time event.
  Status update_discrete_states(bool* next_time_defined, double* next_time_s) noexcept;

  // ---- directional derivatives: sensitivity = (d unknowns / d knowns) seed, or its transpose times
  // the seed (`adjoint`), at the current time, states and inputs, from the generated Jacobians
  // (ModelInfo::jacobian) when the model has them, else refused. Unknowns are state derivatives and
  // outputs, knowns states and inputs; nu seeds and nk sensitivities when adjoint.
  bool provides_directional_derivatives() const noexcept;
  Status directional_derivative(const std::uint32_t* unknowns, std::size_t nu, const std::uint32_t* knowns,
                                std::size_t nk, const double* seed, double* sensitivity,
                                bool adjoint = false) noexcept;

  // ---- FMU state: plain data
  struct Snapshot;
  Snapshot* get_state() noexcept;  ///< nullptr (and an error logged) when memory runs out
  Status set_state(const Snapshot* s) noexcept;
  static void free_state(Snapshot* s) noexcept;
  std::size_t serialized_size() const noexcept;
  Status serialize(const Snapshot* s, std::uint8_t* out, std::size_t size) noexcept;
  Snapshot* deserialize(const std::uint8_t* in, std::size_t size) noexcept;  ///< nullptr on bad data

  /// Logs an error (always) and returns kError; also puts the instance in the failed mode when `fatal`.
  Status error(const char* fmt, ...) noexcept __attribute__((format(printf, 2, 3)));
  Status warning(const char* fmt, ...) noexcept __attribute__((format(printf, 2, 3)));
  void info(const char* fmt, ...) noexcept __attribute__((format(printf, 2, 3)));

  // OdeRhs
  int size() const noexcept override { return m_->num_states; }
  void derivatives(double t, const double* x, double* dx) noexcept override;
  bool jacobian(double t, const double* x, double* jx) noexcept override;  // the generated one, as natively

 private:
  struct Data {  // everything a snapshot holds
    double t = 0.0;
    std::vector<double> x, u, p, y_latched;
    std::vector<char> state_set;
    std::int64_t next_hit = 0;  // discrete: index of the next sample hit (t = next_hit * Ts)
    Mode mode = Mode::kInstantiated;
    bool params_dirty = true;
    bool latched = false;  // discrete ME: outputs latched at the last sample hit
  };
  Status check_mode(const char* function, std::initializer_list<Mode> allowed) noexcept;
  bool before_initialized() const noexcept {
    return d_.mode == Mode::kInstantiated || d_.mode == Mode::kConfiguration ||
           d_.mode == Mode::kInitialization;
  }
  void refresh() noexcept;  // derived parameters, and the initial states while not yet initialised
  void compute_outputs() noexcept;
  Status get_one(std::uint32_t vr, double* v) noexcept;
  Status set_one(std::uint32_t vr, double v) noexcept;
  void apply_initial_states() noexcept;
  void log(Status s, const char* category, const char* fmt, va_list ap) noexcept;

  const gen::ModelInfo* m_;
  Interface iface_;
  LogFn log_;
  void* log_self_;
  bool logging_on_;
  char name_[128];
  char msg_[1024];
  Data d_;
  Mode& mode_ = d_.mode;
  std::vector<double> y_, dx_, x_next_, x_user_;
  std::vector<double> jx_, ju_, jyx_, jyu_;  // the generated Jacobians (ju_ also beside jacobian())
  bool outputs_valid_ = false;
  int solver_ = 4;        // 1-based kSolverNames
  double solver_step_s_;  // [s]
  std::unique_ptr<Integrator> integrator_;
};

}  // namespace vmsim::fmi
