#pragma once
// Bounded polling for the network tests: wait for a condition, never sleep as the assertion.
// The limit is only reached by a failure, so it is generous: under ThreadSanitizer, beside
// another suite on two shared cores, a CURVE link draining a backlog took over 10 s.
#include <chrono>
#include <functional>
#include <thread>

namespace heed::test {

inline bool waitFor(const std::function<bool()>& condition,
                    std::chrono::milliseconds limit = std::chrono::milliseconds(60000)) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return condition();
}

}  // namespace heed::test
