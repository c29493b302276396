#pragma once
// Counts every heap allocation of the program that links the heed_allocation_counter library
// (heed-bench and the allocation tests): the global operator new family is replaced and the C
// allocation functions (malloc, calloc, realloc, posix_memalign, aligned_alloc, memalign) are
// interposed, so C++ objects, std containers and cv::Mat buffers (OpenCV allocates through
// posix_memalign) are all counted. Allocations made while a heed::core::ExternalCallScope is
// open on the thread (inside OpenCV's StereoSGBM::compute and detectMultiScale, which allocate
// on every call) are counted apart, so heed's own allocations are the difference.
// Threading: counters are kept per thread (thread-local) and for the process (atomic); an
// AllocationScope counts the thread that made it.
#include <cstdint>

namespace heed::app {

struct AllocationCounts {
  std::uint64_t allocations = 0;           // calls that returned new memory
  std::uint64_t bytes = 0;                 // bytes requested by those calls
  std::uint64_t external_allocations = 0;  // of those, inside an ExternalCallScope (OpenCV)
  std::uint64_t external_bytes = 0;
  std::uint64_t ownAllocations() const { return allocations - external_allocations; }  // heed's
};

AllocationCounts threadAllocations();   // the calling thread, since it started
AllocationCounts processAllocations();  // all threads, since the process started

// Counts the calling thread's allocations between construction and count().
class AllocationScope {
 public:
  AllocationScope() : start_(threadAllocations()) {}
  AllocationCounts count() const {
    const AllocationCounts now = threadAllocations();
    return {now.allocations - start_.allocations, now.bytes - start_.bytes,
            now.external_allocations - start_.external_allocations,
            now.external_bytes - start_.external_bytes};
  }

 private:
  AllocationCounts start_;
};

}  // namespace heed::app
