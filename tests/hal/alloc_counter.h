#pragma once

/// Counts heap allocations made by the current thread while a Counting object lives: operator
/// new always, and malloc/calloc/realloc too except under AddressSanitizer (which owns malloc).
namespace vmsim::test {

class Counting {
 public:
  Counting();
  ~Counting();
  Counting(const Counting&) = delete;
  Counting& operator=(const Counting&) = delete;
  long allocations() const noexcept;
};

/// False under AddressSanitizer: only operator new is counted there.
bool counts_malloc() noexcept;

}  // namespace vmsim::test
