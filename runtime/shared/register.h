#pragma once

namespace vmsim {
class Registry;
}

namespace vmsim::shared {

/// Adds shared control's kinds to a registry: the operator source `human`, the task `road` and
/// the automation modes `non-cooperative` and `cooperative` (every front end does: the vmsim command and the
/// Python module, through vmsim_add_kinds()).
void register_kinds(Registry& registry);

}  // namespace vmsim::shared
