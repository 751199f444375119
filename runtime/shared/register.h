#pragma once

namespace vmsim {
class Registry;
}

namespace vmsim::shared {

/// Adds shared control's kinds to a registry: the operator source `human`, the task `road` and
/// the automation modes `non-cooperative` and `cooperative` (the vmsim CLI does it at start-up).
void register_kinds(Registry& registry);

}  // namespace vmsim::shared
