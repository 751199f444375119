#pragma once

namespace vmsim {
class Registry;
}

namespace vmsim::hal {

/// Registers the HAL's kinds: the operator-source kind `rig` (every device of a rig file as one
/// source), the configuration file `rig-file` and the rig file's source types, for `vmsim schema`
/// (every front end does: the vmsim command and the Python module, through vmsim_add_kinds()).
void register_kinds(Registry& registry);

}  // namespace vmsim::hal
