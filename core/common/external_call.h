#pragma once
// ExternalCallScope: marks a call into third-party code that is known to allocate internally
// (OpenCV's StereoSGBM::compute and CascadeClassifier::detectMultiScale, which core/README.md §12
// mandates and which take no caller-provided scratch memory). While one is open on a thread,
// externalCallDepth() on that thread is > 0, so an allocation counter (heed-bench, tests) can
// tell the allocations inside those calls from the ones in heed's own code (core/README.md §12).
//
// Cost: one thread-local increment and decrement; no allocation, no lock. Scopes nest.
// Threading: the depth is per thread; a scope must be closed on the thread that opened it
// (it is an RAII object on the stack).
namespace heed::core {

namespace detail {
inline thread_local int external_call_depth = 0;
}  // namespace detail

// Number of ExternalCallScopes open on the calling thread (0 = heed's own code).
inline int externalCallDepth() noexcept { return detail::external_call_depth; }

class ExternalCallScope {
 public:
  ExternalCallScope() noexcept { ++detail::external_call_depth; }
  ~ExternalCallScope() { --detail::external_call_depth; }
  ExternalCallScope(const ExternalCallScope&) = delete;
  ExternalCallScope& operator=(const ExternalCallScope&) = delete;
};

}  // namespace heed::core
