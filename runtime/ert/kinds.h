#pragma once

namespace vmsim {
class Registry;
}

namespace vmsim::ert {

/// Registers the task kind `ert`: an Embedded Coder model from its shared library (every front end
/// does, through vmsim_add_kinds()).
void register_kinds(Registry& registry);

}  // namespace vmsim::ert
