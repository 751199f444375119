// Global allocation hooks for the zero-allocation tests of the real-time path.
#include "tests/support/alloc_counter.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>

// These replace the global allocation functions: free() on memory from our own operator new
// (which calls malloc) is correct, whatever GCC infers after inlining.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

// A sanitizer's runtime owns malloc (ASan's and TSan's interceptors): replacing it there would hand
// their free() memory they never allocated.
// GCC names them with macros, clang 14 with __has_feature.
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define VMSIM_TEST_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__) || defined(VMSIM_TEST_SANITIZED)
#define VMSIM_TEST_COUNT_MALLOC 0
#else
#define VMSIM_TEST_COUNT_MALLOC 1
#endif

namespace {
thread_local int t_armed = 0;  // > 0 counting; < 0 inside our operator new (count once)
std::atomic<long> g_count{0};
inline void note() noexcept {
  if (t_armed > 0) g_count.fetch_add(1, std::memory_order_relaxed);
}
// One allocation, counted once although operator new calls malloc.
void* counted_malloc(std::size_t n) noexcept {
  note();
  t_armed = -t_armed;
  void* p = std::malloc(n ? n : 1);
  t_armed = -t_armed;
  return p;
}
void* counted_aligned(std::size_t n, std::align_val_t a) noexcept {
  note();
  t_armed = -t_armed;
  void* p = nullptr;
  if (posix_memalign(&p, std::max(sizeof(void*), static_cast<std::size_t>(a)), n ? n : 1) != 0) p = nullptr;
  t_armed = -t_armed;
  return p;
}
}  // namespace

namespace vmsim::test {
Counting::Counting() {
  g_count.store(0);
  t_armed = 1;
}
Counting::~Counting() { t_armed = 0; }
long Counting::allocations() const noexcept { return g_count.load(); }
void Counting::reset() noexcept { g_count.store(0); }
void Counting::stop() noexcept { t_armed = 0; }
bool counts_malloc() noexcept { return VMSIM_TEST_COUNT_MALLOC != 0; }
void keep(const void* p) noexcept { asm volatile("" : : "r"(p) : "memory"); }
}  // namespace vmsim::test

#if VMSIM_TEST_COUNT_MALLOC
// glibc lets a program replace malloc; these forward to glibc's own allocator after counting, so
// C libraries (libevdev, Cyclone DDS) are counted too.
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
  if (void* p = counted_malloc(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counted_malloc(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return counted_malloc(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  if (void* p = counted_aligned(n, a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
