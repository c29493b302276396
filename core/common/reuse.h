#pragma once
// Resizing a vector of values that own buffers (strings, vectors, Mats) without freeing or
// allocating them: elements the vector no longer needs are parked in `spare` and taken back
// from there when it grows again, so once a size has been seen a frame allocates nothing
// (core/README.md §12). Header-only; not thread-safe (the caller owns both vectors).
#include <cstddef>
#include <utility>
#include <vector>

namespace heed::core {

// Makes out.size() == n, growing from `spare` first.
template <typename T>
void resizeReusing(std::vector<T>& out, std::size_t n, std::vector<T>& spare) {
  while (out.size() > n) {
    spare.push_back(std::move(out.back()));
    out.pop_back();
  }
  while (out.size() < n) {
    if (spare.empty()) {
      out.emplace_back();
    } else {
      out.push_back(std::move(spare.back()));
      spare.pop_back();
    }
  }
}

}  // namespace heed::core
