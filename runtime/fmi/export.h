#pragma once

#include <string>

#include "runtime/fmi/model_description.h"
#include "vmsim_model.h"

/// `vmsim fmu export`: a generated model as an FMU file.
namespace vmsim::fmi {

struct ExportOptions {
  int fmi_version = 2;
  Interfaces interfaces;
  std::string output;      ///< the .fmu file
  std::string binary_dir;  ///< the FMU binaries: share/vmsim/fmu/binaries (runtime/cli/install_paths.h)
  std::string source_dir;  ///< the tree sources/ is copied from: share/vmsim/fmu/sources, or the source tree
};

/// Writes the FMU (as FILE.part, renamed when complete). Throws std::runtime_error naming what is
/// missing (a binary not built: the target to build) or what failed to write.
void export_fmu(const gen::ModelInfo& m, const ExportOptions& o);

/// The files of an FMU's sources/ folder, relative to the vmsim source tree (model-specific ones included).
std::vector<std::string> fmu_source_files(const gen::ModelInfo& m, int fmi_version);

}  // namespace vmsim::fmi
