#pragma once

#include <filesystem>
#include <string>

#include "runtime/sched/task.h"

namespace vmsim::test {

/// A fresh temporary folder for one test.
std::filesystem::path temp_dir(const std::string& name);
/// Writes a file and returns its path.
std::string write_file(const std::filesystem::path& path, const std::string& text);
/// The whole file.
std::string slurp(const std::filesystem::path& path);
/// The scenario folder of the source tree.
std::string scenario_path(const std::string& file);

}  // namespace vmsim::test
