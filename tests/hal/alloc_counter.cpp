// Global allocation hooks for the zero-allocation tests of the real-time path.
#include "alloc_counter.h"

#include <atomic>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define VMSIM_TEST_COUNT_MALLOC 0
#else
#define VMSIM_TEST_COUNT_MALLOC 1
#endif

namespace {
thread_local int t_armed = 0;
std::atomic<long> g_count{0};
inline void note() noexcept {
  if (t_armed > 0) g_count.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

namespace vmsim::test {
Counting::Counting() {
  g_count.store(0);
  t_armed = 1;
}
Counting::~Counting() { t_armed = 0; }
long Counting::allocations() const noexcept { return g_count.load(); }
bool counts_malloc() noexcept { return VMSIM_TEST_COUNT_MALLOC != 0; }
}  // namespace vmsim::test

#if VMSIM_TEST_COUNT_MALLOC
// glibc lets a program replace malloc; these forward to glibc's own allocator after counting, so
// C libraries (libevdev) are counted too.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b) {
  note();
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}
}
#endif

void* operator new(std::size_t n) {
  note();
#if VMSIM_TEST_COUNT_MALLOC
  t_armed = -t_armed;  // malloc below is the same allocation: count it once
  void* p = std::malloc(n ? n : 1);
  t_armed = -t_armed;
#else
  void* p = std::malloc(n ? n : 1);
#endif
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
