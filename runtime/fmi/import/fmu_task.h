#pragma once

#include "runtime/core/registry.h"
#include "runtime/scenario/kinds.h"

/// The scenario task kind `fmu`: a third-party FMU (FMI 2.0 or 3.0, Co-Simulation or Model
/// Exchange) stepped at its task's rate, its outputs on the bus (docs/fmi.md).
namespace vmsim::fmi {

/// The schema of `tasks[]` entries of kind `fmu`.
Schema fmu_task_schema();
/// Builds the task: unpacks the FMU, loads its binary, reads `params:` and `inputs:`.
BuiltTask make_fmu_task(const ConfigNode& config, const BuildContext& context);
/// Registers the kind.
void register_kinds(Registry& registry);

}  // namespace vmsim::fmi
