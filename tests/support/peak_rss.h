#pragma once
// The peak resident memory a piece of code adds, to show that a parser refuses a hostile size
// before allocating it: the kernel's high-water mark is reset to the current resident size
// (writing 5 to /proc/self/clear_refs), the code runs, and VmHWM is read back.
#include <fstream>
#include <string>

namespace heed::test {

inline long procStatusKb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string k;
  long v = -1;
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(std::string(key).size()));
  return v;
}

class PeakRss {
 public:
  PeakRss() {
    std::ofstream("/proc/self/clear_refs") << "5";
    start_kb_ = procStatusKb("VmRSS:");
    reset_ = procStatusKb("VmHWM:") - start_kb_ < 1024;  // the peak now is (about) the present
  }
  bool valid() const { return reset_ && start_kb_ > 0; }  // false: the kernel kept an old peak
  double growthMb() const { return (procStatusKb("VmHWM:") - start_kb_) / 1024.0; }

 private:
  long start_kb_ = 0;
  bool reset_ = false;
};

}  // namespace heed::test
