#pragma once
// Reads a whole file that must not exceed a size: the size is checked before anything is
// allocated, so a huge or endless file (a device, a damaged download) is refused with a
// message instead of exhausting memory. Plain function, thread-safe.
#include <cstdint>
#include <string>

#include "core/common/result.h"

namespace heed::core {

// `what` names the kind of file in messages ("camera file", "PFM image" …).
Result<std::string> readBoundedFile(const std::string& path, std::uint64_t max_bytes,
                                    const std::string& what);

}  // namespace heed::core
