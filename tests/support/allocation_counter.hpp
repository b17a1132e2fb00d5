#pragma once
// Process-wide heap-allocation counter for the tests and the benchmarks (glibc, GCC or Clang).
//
// Including this header DEFINES the program's replacement global operator new / delete (every form:
// plain, array, nothrow, sized, aligned) and interposes malloc / calloc / realloc / free, forwarding to
// glibc's __libc_* entry points. So it must be included by exactly ONE translation unit per executable
// (a second one is a multiple-definition link error, not a silent double count).
//
// Every allocation, from any thread, adds one to a relaxed atomic counter; frees are not counted.
// Two ways to read it:
//   lash::test_support::allocations()   total since the program started (read it before and after a
//                                       region: the difference is what the region allocated);
//   lash::test_support::CountingScope   the same difference, from its construction to count().
// A freshly constructed CountingScope immediately followed by count() reads 0 on one thread; other
// threads allocating meanwhile are counted too (the counter is process-wide on purpose: a real-time
// step must not allocate through a helper thread either).
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace lash::test_support {

namespace detail {
inline std::atomic<long long> g_allocations{0};
inline void note_allocation() noexcept { g_allocations.fetch_add(1, std::memory_order_relaxed); }
}  // namespace detail

/// Whether malloc / calloc / realloc are counted: not under AddressSanitizer, whose own interceptors
/// take precedence over the definitions below (operator new, replaced by a definition, is counted in
/// every build; the Release build counts both).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kCountsMalloc = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kCountsMalloc = false;
#else
inline constexpr bool kCountsMalloc = true;
#endif
#else
inline constexpr bool kCountsMalloc = true;
#endif

/// Heap allocations (operator new of any form, malloc, calloc, realloc) since the program started.
inline long long allocations() noexcept { return detail::g_allocations.load(std::memory_order_relaxed); }

/// Counts the allocations made between its construction and each call of count().
class CountingScope {
 public:
  CountingScope() noexcept : start_(allocations()) {}
  long long count() const noexcept { return allocations() - start_; }

 private:
  long long start_;
};

}  // namespace lash::test_support

// ---- the replacements ----------------------------------------------------------------------------
// glibc exports its allocator under these names too; calling them directly keeps the counted
// malloc from recursing into itself.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
  lash::test_support::detail::note_allocation();
  return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b) {
  lash::test_support::detail::note_allocation();
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) {
  lash::test_support::detail::note_allocation();
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
}

namespace lash::test_support::detail {
inline void* counted_new(std::size_t n) noexcept {
  note_allocation();
  return __libc_malloc(n == 0 ? 1 : n);
}
inline void* counted_new_aligned(std::size_t n, std::align_val_t al) noexcept {
  note_allocation();
  return __libc_memalign(static_cast<std::size_t>(al), n == 0 ? 1 : n);
}
}  // namespace lash::test_support::detail

void* operator new(std::size_t n) {
  if (void* p = lash::test_support::detail::counted_new(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = lash::test_support::detail::counted_new(n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return lash::test_support::detail::counted_new(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return lash::test_support::detail::counted_new(n); }
void* operator new(std::size_t n, std::align_val_t al) {
  if (void* p = lash::test_support::detail::counted_new_aligned(n, al)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t al) {
  if (void* p = lash::test_support::detail::counted_new_aligned(n, al)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  return lash::test_support::detail::counted_new_aligned(n, al);
}
void* operator new[](std::size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  return lash::test_support::detail::counted_new_aligned(n, al);
}
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { __libc_free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { __libc_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { __libc_free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { __libc_free(p); }
