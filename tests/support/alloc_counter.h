#pragma once

/// Counts heap allocations made by the current thread while a Counting object lives: every form
/// of operator new always, and malloc/calloc/realloc too except under AddressSanitizer (which
/// owns malloc). Link the `vmsim_test_alloc` object library: it replaces the global allocation
/// functions of the test program. The zero-allocation tests of the real-time path use it.
namespace vmsim::test {

class Counting {
 public:
  Counting();  ///< resets the count and starts counting on this thread
  ~Counting();
  Counting(const Counting&) = delete;
  Counting& operator=(const Counting&) = delete;
  /// Allocations counted since construction (or the last reset()).
  long allocations() const noexcept;
  void reset() noexcept;
  /// Stops counting on this thread early (the count stays readable).
  void stop() noexcept;
};

/// False under AddressSanitizer and ThreadSanitizer: only operator new is counted there.
bool counts_malloc() noexcept;

/// Hides `p` from the optimiser. A compiler may elide a new/delete pair whose memory is never used
/// (clang does), so the counter's self-tests pass what they allocate here to be sure it happens.
void keep(const void* p) noexcept;

}  // namespace vmsim::test
