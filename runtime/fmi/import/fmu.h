#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/fmi/import/description.h"

/// An FMU as vmsim runs it: unpacked, its model description read, its binary loaded, and one
/// instance of it behind one interface for FMI 2.0 and 3.0.
namespace vmsim::fmi {

enum class Interface { kCoSimulation, kModelExchange };
const char* interface_name(Interface i) noexcept;  ///< "Co-Simulation", "Model Exchange"
/// Why an FMU of this description cannot be run through `iface` ("the FMU has no Model Exchange
/// interface (it has Co-Simulation)"), or "" when it can.
std::string missing_interface(const Description& d, Interface iface);

/// What the FMU's logger said last, and how often; written from the FMU's callbacks without
/// allocating once the instance is set up.
struct FmuLog {
  bool setup = true;       ///< while true, every message is also kept in `setup_text`
  std::string setup_text;  ///< the messages of instantiation and initialisation
  char last[512] = {};     ///< the last message at warning or worse
  int last_status = 0;     ///< its status (1 warning, 2 discard, 3 error, 4 fatal)
  long warnings = 0, errors = 0;
  std::string instance;  ///< the instance's name
  void add(int status, const char* category, const char* text) noexcept;
};

/// Flags of one round of event handling (fmi2EventInfo, fmi3UpdateDiscreteStates' results).
struct EventUpdate {
  bool discrete_states_need_update = false;
  bool terminate = false;
  bool state_values_changed = false;
  bool next_event_time_defined = false;
  double next_event_time_s = 0.0;
};

/// One instance of an unpacked, loaded FMU. The set-up calls (up to exit_initialization) throw
/// std::runtime_error with the FMU's own messages; the calls of the loop are noexcept and return
/// false on a status of error or worse (failure() says which call and what the FMU logged).
class Fmu {
 public:
  /// Unpacks `path` into a fresh temporary folder, reads the model description and loads the
  /// binary of `iface` for this platform. Throws std::runtime_error naming the file and the
  /// reason (not a zip, no binary for x86-64 Linux, a missing function, needs an execution tool).
  static std::unique_ptr<Fmu> open(const std::string& path, Interface iface);
  /// The same with the model description already read from `path` (read_description).
  static std::unique_ptr<Fmu> open(const std::string& path, Description d, Interface iface);
  /// The model description alone (to choose the interface before loading one).
  static Description read_description(const std::string& path);
  virtual ~Fmu();

  const Description& description() const noexcept { return desc_; }
  Interface interface() const noexcept { return iface_; }
  const std::string& path() const noexcept { return path_; }
  const std::string& binary() const noexcept { return binary_; }
  FmuLog& log() noexcept { return log_; }

  /// Set-up: instantiate (with `values_hint`: the most values of one type moved in one call).
  virtual void instantiate(const std::string& instance_name, std::size_t values_hint) = 0;
  virtual void enter_initialization(double start_s) = 0;
  virtual void exit_initialization() = 0;
  virtual void set_string(std::uint32_t vr, const std::string& value) = 0;
  virtual void set_binary(std::uint32_t vr, const std::vector<std::uint8_t>& value) = 0;
  /// For descriptions: a String variable's value ("" on failure).
  virtual std::string get_string(std::uint32_t vr) = 0;

  /// Values of one type as doubles: integers rounded to the nearest (half away from zero) and
  /// saturated to the type's range, Booleans nonzero -> true. At most `values_hint` at once.
  virtual bool get(VarType type, const std::uint32_t* vrs, std::size_t n, double* out) noexcept = 0;
  virtual bool set(VarType type, const std::uint32_t* vrs, std::size_t n, const double* in) noexcept = 0;

  // Co-Simulation
  /// One communication step from t to t + h; `terminate` when the FMU asks to end the simulation.
  virtual bool do_step(double t_s, double h_s, bool& terminate) noexcept = 0;

  // Model Exchange
  virtual bool set_time(double t_s) noexcept = 0;
  virtual bool set_states(const double* x, std::size_t n) noexcept = 0;
  virtual bool get_states(double* x, std::size_t n) noexcept = 0;
  virtual bool derivatives(double* dx, std::size_t n) noexcept = 0;
  virtual bool event_indicators(double* z, std::size_t n) noexcept = 0;
  virtual bool completed_step(bool& enter_event_mode, bool& terminate) noexcept = 0;
  virtual bool enter_event_mode() noexcept = 0;
  virtual bool update_discrete_states(EventUpdate& u) noexcept = 0;
  virtual bool enter_continuous_time_mode() noexcept = 0;
  /// The numbers of continuous states and event indicators the instance reports (FMI 3.0 asks
  /// the instance; FMI 2.0 takes the model description's).
  virtual std::size_t state_count() = 0;
  virtual std::size_t event_indicator_count() = 0;

  /// Terminates (when initialised) and frees the instance; safe to call twice.
  virtual void free_instance() noexcept = 0;

  /// "fmi2DoStep returned fmi2Error at t = ...: <what the FMU logged>" for the last failed call.
  std::string failure() const;

 protected:
  Fmu() = default;
  void failed(const char* call, int status, double t_s) noexcept;
  Description desc_;
  Interface iface_ = Interface::kCoSimulation;
  std::string path_, dir_, binary_, resources_;
  void* lib_ = nullptr;
  FmuLog log_;
  const char* failed_call_ = nullptr;
  int failed_status_ = 0;
  double failed_t_ = 0.0;

 private:
  friend struct FmuLoader;
};

}  // namespace vmsim::fmi
