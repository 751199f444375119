#pragma once

namespace vmsim {
class Registry;
}

namespace vmsim::dds {

/// Registers the task kind `dds`, the automation mode `external` and the operator-source kind `dds`
/// (every front end does: the vmsim command and the Python module, through vmsim_add_kinds()).
void add_dds_kinds(Registry& registry);

}  // namespace vmsim::dds
