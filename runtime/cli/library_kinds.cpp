#include "runtime/cli/library_kinds.h"

// The header of each library's registration function (generated from vmsim_add_kinds()).
#include "vmsim_kinds_headers.inc"

namespace vmsim {

void register_library_kinds(Registry& registry) {
#define VMSIM_KINDS(function) function(registry);
#include "vmsim_kinds_functions.inc"
#undef VMSIM_KINDS
  (void)registry;  // a build without such libraries
}

}  // namespace vmsim
