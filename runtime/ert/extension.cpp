// The ERT adapter's part of the `vmsim` command (its scenario kind `ert` is in kinds.cpp, for every
// front end).
#include "runtime/cli/extension.h"

void vmsim_extension_ert(vmsim::Extension& ext) { (void)ext; }
