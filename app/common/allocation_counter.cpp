#include "app/common/allocation_counter.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>

#include "core/common/external_call.h"

// The C allocation entry points are interposed (the executable's definitions win over libc's
// for every shared library, OpenCV included) and forward to glibc's own implementations.
// Memory is still freed by libc's free(), which is not replaced.

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
}

namespace {

std::atomic<std::uint64_t> g_allocations{0};
std::atomic<std::uint64_t> g_bytes{0};
std::atomic<std::uint64_t> g_external_allocations{0};
std::atomic<std::uint64_t> g_external_bytes{0};
thread_local std::uint64_t t_allocations = 0;
thread_local std::uint64_t t_bytes = 0;
thread_local std::uint64_t t_external_allocations = 0;
thread_local std::uint64_t t_external_bytes = 0;

inline void countAllocation(std::size_t bytes) {
  ++t_allocations;
  t_bytes += bytes;
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  g_bytes.fetch_add(bytes, std::memory_order_relaxed);
  // Inside a third-party call marked with heed::core::ExternalCallScope (OpenCV's SGBM and
  // cascade), counted apart so that heed's own allocations can be told from them.
  if (heed::core::externalCallDepth() > 0) {
    ++t_external_allocations;
    t_external_bytes += bytes;
    g_external_allocations.fetch_add(1, std::memory_order_relaxed);
    g_external_bytes.fetch_add(bytes, std::memory_order_relaxed);
  }
}

}  // namespace

// Under a sanitizer the C entry points are left to the sanitizer's allocator: forwarding them
// to glibc would hand it blocks it did not allocate. Only the operator new family is counted.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define HEED_COUNT_C_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define HEED_COUNT_C_ALLOCATIONS 0
#endif
#endif
#ifndef HEED_COUNT_C_ALLOCATIONS
#define HEED_COUNT_C_ALLOCATIONS 1
#endif

#if HEED_COUNT_C_ALLOCATIONS
extern "C" {

void* malloc(std::size_t size) {
  void* p = __libc_malloc(size);
  if (p) countAllocation(size);
  return p;
}

void* calloc(std::size_t n, std::size_t size) {
  void* p = __libc_calloc(n, size);
  if (p) countAllocation(n * size);
  return p;
}

void* realloc(void* ptr, std::size_t size) {
  void* p = __libc_realloc(ptr, size);
  if (p && size > 0) countAllocation(size);
  return p;
}

void* memalign(std::size_t alignment, std::size_t size) {
  void* p = __libc_memalign(alignment, size);
  if (p) countAllocation(size);
  return p;
}

void* aligned_alloc(std::size_t alignment, std::size_t size) {
  void* p = __libc_memalign(alignment, size);
  if (p) countAllocation(size);
  return p;
}

int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, size);
  if (!p) return ENOMEM;
  countAllocation(size);
  *out = p;
  return 0;
}

}  // extern "C"
#endif  // HEED_COUNT_C_ALLOCATIONS

namespace {

void* newImpl(std::size_t size) {
  if (size == 0) size = 1;
  for (;;) {
    if (void* p = std::malloc(size)) {
      if (!HEED_COUNT_C_ALLOCATIONS) countAllocation(size);
      return p;
    }
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

void* newAlignedImpl(std::size_t size, std::align_val_t al) {
  std::size_t alignment = std::max(static_cast<std::size_t>(al), sizeof(void*));
  if (size == 0) size = 1;
  for (;;) {
    void* p = nullptr;
    if (posix_memalign(&p, alignment, size) == 0) {
      if (!HEED_COUNT_C_ALLOCATIONS) countAllocation(size);
      return p;
    }
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

}  // namespace

void* operator new(std::size_t size) { return newImpl(size); }
void* operator new[](std::size_t size) { return newImpl(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return newImpl(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return newImpl(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t size, std::align_val_t al) { return newAlignedImpl(size, al); }
void* operator new[](std::size_t size, std::align_val_t al) { return newAlignedImpl(size, al); }
void* operator new(std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  try {
    return newAlignedImpl(size, al);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  try {
    return newAlignedImpl(size, al);
  } catch (...) {
    return nullptr;
  }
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

namespace heed::app {

AllocationCounts threadAllocations() {
  return {t_allocations, t_bytes, t_external_allocations, t_external_bytes};
}

AllocationCounts processAllocations() {
  return {g_allocations.load(std::memory_order_relaxed), g_bytes.load(std::memory_order_relaxed),
          g_external_allocations.load(std::memory_order_relaxed),
          g_external_bytes.load(std::memory_order_relaxed)};
}

}  // namespace heed::app
