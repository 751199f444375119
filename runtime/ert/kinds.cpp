// The ERT adapter's scenario kind `ert` and the model YAML's schema, for every front end (the vmsim command,
// the Python module).
#include "runtime/ert/kinds.h"

#include "runtime/ert/ert_config.h"
#include "runtime/ert/ert_task.h"
#include "runtime/scenario/kinds.h"

void vmsim::ert::register_kinds(Registry& registry) {
  add_task_kind(registry, category::kTask, "ert", "an Embedded Coder model from its shared library", "plant",
                ert_task_schema(), make_ert_task);
  registry.add(category::kFile, "ert-model",
               "an Embedded Coder model's YAML: its library, entry points, I/O fields and step (docs/ert.md)",
               ert_model_schema(), FileCheck([](const std::string& path) { (void)load_config(path); }));
}
