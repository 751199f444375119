#pragma once

#include <exception>
#include <functional>
#include <string>

namespace vmsim::test {

/// What `f` throws (its what()), or "(no error)".
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace vmsim::test
