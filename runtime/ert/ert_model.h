#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/ert/ert_config.h"

namespace vmsim::ert {

/// One loaded Embedded Coder model: its shared library opened with RTLD_LOCAL (its globals and
/// its copies of the shared utilities stay private to it), its entry points resolved and their
/// calls prepared (libffi) from the config, its ExtU/ExtY structures located (globals of the
/// library, size-checked against the library's symbol table) or owned here.
///
/// A model whose data are globals (no instance.create) can be loaded once per process: a second
/// load of the same library would share its globals and is refused.
class ErtModel {
 public:
  /// Opens and checks; throws std::runtime_error naming the config, the library and what is wrong.
  explicit ErtModel(Config config);
  ~ErtModel();
  ErtModel(const ErtModel&) = delete;
  ErtModel& operator=(const ErtModel&) = delete;

  const Config& config() const noexcept { return config_; }

  /// Non-RT: create (reusable code), then initialize. Throws when create returns null.
  void initialize();
  /// Non-RT: terminate (if the config names it), then destroy (if named); once, only after
  /// initialize().
  void terminate() noexcept;
  bool initialized() const noexcept { return initialized_; }

  /// Real-time safe. The outputs of one base step: output() (split form), or the base rate's step
  /// and the step of every slower rate with a hit in this base step, base rate first (as
  /// Embedded Coder's rt_OneStep runs them).
  void output_phase() noexcept;
  /// Real-time safe. The state update of the base step (split form: update()); counts the step.
  void update_phase() noexcept;
  /// Base steps taken since initialize().
  std::uint64_t base_steps() const noexcept { return base_steps_; }

  /// Real-time safe field access, converted from/to double (integers rounded and saturated,
  /// booleans != 0).
  void set_input(int field, double value) noexcept;
  double input(int field) const noexcept;
  double output(int field) const noexcept;

  /// The address of a symbol of this model's library (for tests of the isolation), or null.
  void* symbol(const char* name) const noexcept;

 private:
  struct Call;
  std::unique_ptr<Call> prepare(const EntryPoint& e, int tid);
  void invoke(Call& c) noexcept;
  unsigned char* locate(const StructLayout& s, std::vector<double>& owned, const char* what);
  void release() noexcept;  // forgets this user of the library and closes it

  Config config_;
  void* handle_ = nullptr;
  void* instance_ = nullptr;                  // RT_MODEL pointer of reusable code
  std::vector<double> in_owned_, out_owned_;  // 8-byte aligned buffers when not globals
  unsigned char* in_ = nullptr;
  unsigned char* out_ = nullptr;
  std::unique_ptr<Call> create_, destroy_, initialize_, output_, update_, terminate_;
  std::vector<std::unique_ptr<Call>> steps_;  // per rate
  std::vector<int> ratios_;
  std::uint64_t base_steps_ = 0;
  bool initialized_ = false;
};

}  // namespace vmsim::ert
