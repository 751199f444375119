// The ERT adapter's part of the `vmsim` command: the scenario task kind `ert`.
#include "runtime/cli/extension.h"
#include "runtime/ert/ert_task.h"
#include "runtime/scenario/kinds.h"

void vmsim_extension_ert(vmsim::Extension& ext) {
  vmsim::add_task_kind(ext.registry, vmsim::category::kTask, "ert",
                       "an Embedded Coder model from its shared library", "plant",
                       vmsim::ert::ert_task_schema(), vmsim::ert::make_ert_task);
}
