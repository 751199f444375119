// The ERT adapter's part of the `vmsim` command: the scenario task kind `ert`.
#include "runtime/cli/extension.h"
#include "runtime/ert/ert_task.h"
#include "runtime/scenario/registry.h"

void vmsim_extension_ert(vmsim::Extension& ext) {
  ext.registry.add_task_kind("ert",
                             "an Embedded Coder model (keys: config, a model YAML as in docs/ert.md; name, "
                             "prefix, rate, inputs)",
                             vmsim::ert::make_ert_task);
}
