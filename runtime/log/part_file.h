#pragma once

#include <string>

/// How every log file is kept while it is written (CSV, MAT, MCAP): as `<path>.part`, renamed to
/// `<path>` only when the log is complete, so that no half-written file looks complete. The texts of
/// its errors, once.
namespace vmsim {

/// `<path>.part`: the name of the log while it is written.
std::string part_path(const std::string& path);
/// The folder of a path ("." for a bare file name), for messages.
std::string folder_of(const std::string& path);
/// "cannot create PATH.part (folder DIR): CAUSE".
std::string part_create_error(const std::string& path, const std::string& cause);
/// "write error on PATH.part (folder DIR): CAUSE; the incomplete WHAT is kept under that name".
std::string part_write_error(const std::string& path, const std::string& cause, const char* what);
/// Renames `<path>.part` to `<path>`. Throws std::runtime_error "cannot rename ... (folder DIR): CAUSE;
/// the WHAT is kept under the first name".
void rename_part(const std::string& path, const char* what);

}  // namespace vmsim
