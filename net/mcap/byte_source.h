#pragma once
// Where the MCAP reader gets its bytes: a file (read with pread, nothing held in memory) or a
// file's bytes held in memory. Threading: one thread at a time.
#include <cstdint>
#include <memory>
#include <string>

#include "core/common/result.h"

namespace heed::net::mcap {

class ByteSource {
 public:
  virtual ~ByteSource() = default;
  virtual std::uint64_t size() const = 0;
  // Copies bytes [offset, offset + n) into `out`; false if they are not all there.
  virtual bool read(std::uint64_t offset, std::uint64_t n, std::string& out) = 0;
};

// Opens `path` for reading; the error names the file and the system's reason.
core::Result<std::unique_ptr<ByteSource>> openFileSource(const std::string& path);
std::unique_ptr<ByteSource> memorySource(std::string bytes);

}  // namespace heed::net::mcap
