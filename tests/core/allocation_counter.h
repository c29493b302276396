#pragma once
// Counts the heap allocations (operator new: std::string, std::vector, …) of the test
// executable that includes this header — include it from exactly one file per executable.
// Tests read g_allocations before and after the call they check.
#include <atomic>
#include <cstdlib>
#include <new>

inline std::atomic<long> g_allocations{0};

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
