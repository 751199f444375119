#pragma once

#include <filesystem>

#include "runtime/core/config_node.h"
#include "runtime/scenario/kinds.h"

namespace vmsim {

/// The output file of a log section (`outputs.logs[i]`, any kind): its `file` key checked and made
/// a path inside the run's output folder. Fails at the key (ConfigError) for an empty name, a '/',
/// `.` or `..`, a file the run writes itself (summary.json, checkpoint.vmsimckp), a name ending in
/// `.part` (how an unfinished log is kept), or a folder of that name in the output folder.
std::filesystem::path log_output_path(const ConfigNode& node, const BuildContext& ctx);

/// The `file` key's documentation, for the log kinds' schemas.
inline constexpr const char* kLogFileDoc = "a file name inside the output folder, without '/'";

}  // namespace vmsim
