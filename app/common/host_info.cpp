#include "app/common/host_info.h"

#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define HEED_SANITIZER_HEAP 1
// The sanitizers' allocator replaces malloc (mallinfo2 then reports nothing); this is its own
// count of the bytes handed out and not freed (sanitizer/allocator_interface.h, which gcc's
// packaged headers do not ship).
extern "C" size_t __sanitizer_get_current_allocated_bytes();
#endif

namespace heed::app {

double loadAverage() {
  std::ifstream in("/proc/loadavg");
  double l = -1;
  if (in) in >> l;
  return in ? l : -1;
}

int onlineCpus() {
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<int>(n) : 1;
}

namespace {
double statusFieldMb(const char* key) {
  std::ifstream in("/proc/self/status");
  if (!in) return -1;
  std::string line;
  const std::size_t key_len = std::strlen(key);
  while (std::getline(in, line)) {
    if (line.compare(0, key_len, key) == 0 && line.size() > key_len && line[key_len] == ':') {
      std::istringstream ls(line.substr(key_len + 1));
      double kb = -1;
      ls >> kb;
      return kb < 0 ? -1 : kb / 1024.0;
    }
  }
  return -1;
}
}  // namespace

double peakRssMb() { return statusFieldMb("VmHWM"); }
double currentRssMb() { return statusFieldMb("VmRSS"); }

double heapInUseMb() {
#if defined(HEED_SANITIZER_HEAP)
  return static_cast<double>(__sanitizer_get_current_allocated_bytes()) / (1024.0 * 1024.0);
#elif defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd) / (1024.0 * 1024.0);
#else
  return -1;
#endif
}

}  // namespace heed::app
