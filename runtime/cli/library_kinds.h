#pragma once

#include "runtime/core/registry.h"

namespace vmsim {

/// Registers the scenario kinds of every library built into this vmsim (shared control, DDS, ERT,
/// the HAL's rig ...: each library's vmsim_add_kinds() in its CMakeLists.txt), in the order they
/// were added. The vmsim command and the Python module both call it on default_registry(), so they
/// offer the same kinds.
void register_library_kinds(Registry& registry);

}  // namespace vmsim
