// Counting replacements of the global allocation functions, for the tests that assert how
// often the code under test allocates and for lanegeo_bench_core's allocations per frame.
// Include it in exactly one source file of an executable: every form of operator new and
// delete is replaced (also nothrow and aligned), all on malloc / aligned_alloc / free, so
// that sanitizers see matching pairs. The count is per thread (a benchmark library's own
// threads do not count).
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>

namespace lanegeo::counting {
inline thread_local std::size_t g_allocations = 0;
/// operator new calls made by the calling thread so far.
inline std::size_t allocations() { return g_allocations; }
inline void* countedAlloc(std::size_t n, std::size_t align) {
  ++g_allocations;
  if (align <= alignof(std::max_align_t)) return std::malloc(n == 0 ? 1 : n);
  return std::aligned_alloc(align, (n + align - 1) / align * align);
}
}  // namespace lanegeo::counting

void* operator new(std::size_t n) {
  if (void* p = lanegeo::counting::countedAlloc(n, 0)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return lanegeo::counting::countedAlloc(n, 0); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return lanegeo::counting::countedAlloc(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) {
  if (void* p = lanegeo::counting::countedAlloc(n, static_cast<std::size_t>(a))) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return lanegeo::counting::countedAlloc(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return lanegeo::counting::countedAlloc(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
