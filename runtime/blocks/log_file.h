#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "runtime/core/config_node.h"
#include "runtime/core/schema.h"
#include "runtime/scenario/kinds.h"

/// What every log kind (`outputs.logs[i]`: csv, mat, and those of other libraries) shares: its
/// output file's rules, its keys file, signals and decimation, and how a section reads.
namespace vmsim {

/// The output file of a log section: its `file` key checked and made a path inside the run's
/// output folder. Fails at the key (ConfigError) for an empty name, a '/', `.` or `..`, a file the
/// run writes itself (summary.json, checkpoint.vmsimckp), a name ending in `.part` (how an
/// unfinished log is kept), or a folder of that name in the output folder.
std::filesystem::path log_output_path(const ConfigNode& node, const BuildContext& ctx);

/// The `file` key's documentation.
inline constexpr const char* kLogFileDoc = "a file name inside the output folder, without '/'";

/// Adds the keys every log kind has to its schema: file, signals, decimation.
void add_log_keys(Schema& s);
/// The `decimation` key alone (for a log kind whose other keys differ).
void add_decimation_key(Schema& s);
/// The section's rate: its `rate`, or `decimation` base ticks per row (not both).
TaskSpec log_rate(const ConfigNode& node, const BuildContext& ctx);
/// The task name of the log at ctx.index: log, log2, log3 ...
std::string log_task_name(const BuildContext& ctx);

/// A log section as read with add_log_keys()' keys.
struct LogSection {
  std::filesystem::path path;         ///< log_output_path()
  std::vector<std::string> patterns;  ///< signal names or shell globs, in the section's order
  TaskSpec spec;                      ///< the section's rate, or its decimation
  std::string name;                   ///< the task's name: log, log2, log3 ...
  bool threaded = false;              ///< real time: write from the writer thread, not the loop
};

/// Reads a section bound to a schema with add_log_keys(); fails at the key for an empty list of
/// signals, or decimation and rate both given.
LogSection read_log_section(const ConfigNode& node, const BuildContext& ctx);

}  // namespace vmsim
