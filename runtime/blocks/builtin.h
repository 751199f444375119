#pragma once

#include "runtime/core/registry.h"
#include "runtime/model/model_task.h"
#include "runtime/scenario/kinds.h"

namespace vmsim {

/// Declares the scenario categories and registers the built-in blocks: the generated models
/// (`model`), operator input (`operator`, the `replay` source kind), references, the `drive`
/// controller, the `csv` and `mat` logs and the automation mode `none`.
void register_builtin_blocks(Registry& registry);

/// The process-wide registry with the built-in blocks; the vmsim command and the Python module add
/// the other libraries' kinds here (register_library_kinds(), runtime/cli/library_kinds.h).
Registry& default_registry();

/// How a `solver:` key is written (generated models, Model Exchange FMUs), and its map form.
extern const char* const kSolverForms;
Schema solver_schema();
/// Reads a `solver:` value: `baked`, a method name, or {method, substeps}; fails at the node.
SolverChoice parse_solver(const ConfigNode& solver);

}  // namespace vmsim
