#pragma once
// std::filesystem::exists without the exception: a path the system refuses to look at (a name
// longer than NAME_MAX, a component that is not a folder, no permission) counts as absent, so
// a bad name from a file or a command line becomes the caller's "not found" message.
#include <filesystem>
#include <system_error>

namespace heed::core {

inline bool pathExists(const std::filesystem::path& p) noexcept {
  std::error_code ec;
  return std::filesystem::exists(p, ec);
}

}  // namespace heed::core
