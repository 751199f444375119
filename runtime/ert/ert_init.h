#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

/// `vmsim ert init`: an Embedded Coder code folder read, built into its shared library and
/// described by a model YAML and a starter scenario (docs/ert.md, "vmsim ert init").
namespace vmsim::ert {

/// What `vmsim ert init` is given.
struct InitOptions {
  std::string dir;    ///< the generated folder (model_ert_rtw)
  std::string out;    ///< where the library, YAML and scenario go (default: dir)
  std::string model;  ///< the model's name (default: defines.txt's MODEL, or the folder's)
  std::vector<std::string> include_dirs;  ///< more header folders (_sharedutils, MATLAB's simulink/include)
  std::vector<std::string> defines;       ///< more preprocessor definitions (NAME or NAME=VALUE)
  double step_s = 0.0;                    ///< [s] the fixed step, when the code does not say it
  std::string cc;                         ///< the C compiler (default: $CC, else cc)
  std::string compat_dir;                 ///< vmsim's compat headers (default: the ones of this build)
  bool force = false;                     ///< overwrite an earlier YAML and scenario
  double base_rate_hz = 2000.0;           ///< [Hz] the scenario's base rate, for the task's rate
  double duration_s = 10.0;               ///< [s] of the starter scenario
};

/// What init could not do: the code has a shape it does not handle (the C++ class interface ...),
/// or something it needs is missing. The message says what to do instead. (Exit code 2.)
class InitRefusal : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The build failed (the compiler's messages are in what()). (Exit code 1.)
class InitBuildError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What init wrote and what the user should check.
struct InitResult {
  std::string model;  ///< the model's name
  std::string library, yaml, scenario;
  std::string command;               ///< the build command it ran
  std::vector<std::string> sources;  ///< the C files built into the library
  std::vector<std::string> notes;    ///< what it found and chose
  std::vector<std::string> checks;   ///< what the user should check in the YAML
};

/// Reads `o.dir`, builds the library, writes the model YAML and the starter scenario, and checks
/// the YAML against the library (as `vmsim validate` does). Throws InitRefusal or InitBuildError.
InitResult init_model(const InitOptions& o);

/// The folder of vmsim's compat headers this build was configured with.
std::string default_compat_dir();

}  // namespace vmsim::ert
