#include "core/io/bounded_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace heed::core {

Result<std::string> readBoundedFile(const std::string& path, std::uint64_t max_bytes,
                                    const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return makeError("cannot open " + what + " '" + path + "': " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) return makeError(what + " '" + path + "' is not a regular file");
  const auto bytes = static_cast<std::uint64_t>(st.st_size);
  if (bytes > max_bytes)
    return makeError(what + " '" + path + "' is " + std::to_string(bytes) +
                     " bytes; the limit is " + std::to_string(max_bytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) return makeError("cannot open " + what + " '" + path + "'");
  std::string text(static_cast<std::size_t>(bytes), '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(bytes)))
    return makeError("cannot read " + what + " '" + path + "'");
  return text;
}

}  // namespace heed::core
