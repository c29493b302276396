#include "app/bench/bench_support.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <new>
#include <numeric>
#include <sstream>

#include <time.h>
#include <unistd.h>

#include "core/common/external_call.h"

// ---- allocation counting ------------------------------------------------------------------
// The C allocation entry points are interposed (the executable's definitions win over libc's
// for every shared library, OpenCV included) and forward to glibc's own implementations.
// Memory is still freed by libc's free(), which is not replaced.

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
}

namespace {

std::atomic<std::uint64_t> g_allocations{0};
std::atomic<std::uint64_t> g_bytes{0};
std::atomic<std::uint64_t> g_external_allocations{0};
std::atomic<std::uint64_t> g_external_bytes{0};
thread_local std::uint64_t t_allocations = 0;
thread_local std::uint64_t t_bytes = 0;
thread_local std::uint64_t t_external_allocations = 0;
thread_local std::uint64_t t_external_bytes = 0;

inline void countAllocation(std::size_t bytes) {
  ++t_allocations;
  t_bytes += bytes;
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  g_bytes.fetch_add(bytes, std::memory_order_relaxed);
  // Inside a third-party call marked with heed::core::ExternalCallScope (OpenCV's SGBM and
  // cascade), counted apart so that heed's own allocations can be told from them.
  if (heed::core::externalCallDepth() > 0) {
    ++t_external_allocations;
    t_external_bytes += bytes;
    g_external_allocations.fetch_add(1, std::memory_order_relaxed);
    g_external_bytes.fetch_add(bytes, std::memory_order_relaxed);
  }
}

}  // namespace

extern "C" {

void* malloc(std::size_t size) {
  void* p = __libc_malloc(size);
  if (p) countAllocation(size);
  return p;
}

void* calloc(std::size_t n, std::size_t size) {
  void* p = __libc_calloc(n, size);
  if (p) countAllocation(n * size);
  return p;
}

void* realloc(void* ptr, std::size_t size) {
  void* p = __libc_realloc(ptr, size);
  if (p && size > 0) countAllocation(size);
  return p;
}

void* memalign(std::size_t alignment, std::size_t size) {
  void* p = __libc_memalign(alignment, size);
  if (p) countAllocation(size);
  return p;
}

void* aligned_alloc(std::size_t alignment, std::size_t size) {
  void* p = __libc_memalign(alignment, size);
  if (p) countAllocation(size);
  return p;
}

int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, size);
  if (!p) return ENOMEM;
  countAllocation(size);
  *out = p;
  return 0;
}

}  // extern "C"

namespace {

void* newImpl(std::size_t size) {
  if (size == 0) size = 1;
  for (;;) {
    if (void* p = std::malloc(size)) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

void* newAlignedImpl(std::size_t size, std::align_val_t al) {
  std::size_t alignment = std::max(static_cast<std::size_t>(al), sizeof(void*));
  if (size == 0) size = 1;
  for (;;) {
    void* p = nullptr;
    if (posix_memalign(&p, alignment, size) == 0) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

}  // namespace

void* operator new(std::size_t size) { return newImpl(size); }
void* operator new[](std::size_t size) { return newImpl(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try { return newImpl(size); } catch (...) { return nullptr; }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try { return newImpl(size); } catch (...) { return nullptr; }
}
void* operator new(std::size_t size, std::align_val_t al) { return newAlignedImpl(size, al); }
void* operator new[](std::size_t size, std::align_val_t al) { return newAlignedImpl(size, al); }
void* operator new(std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  try { return newAlignedImpl(size, al); } catch (...) { return nullptr; }
}
void* operator new[](std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  try { return newAlignedImpl(size, al); } catch (...) { return nullptr; }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace heed::bench {

AllocationCounts threadAllocations() {
  return {t_allocations, t_bytes, t_external_allocations, t_external_bytes};
}

AllocationCounts processAllocations() {
  return {g_allocations.load(std::memory_order_relaxed), g_bytes.load(std::memory_order_relaxed),
          g_external_allocations.load(std::memory_order_relaxed),
          g_external_bytes.load(std::memory_order_relaxed)};
}

// ---- timing -------------------------------------------------------------------------------

double percentile(std::vector<double> samples, double p) {
  if (samples.empty()) return 0;
  std::sort(samples.begin(), samples.end());
  p = std::clamp(p, 0.0, 100.0);
  const double rank = p / 100.0 * static_cast<double>(samples.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, samples.size() - 1);
  const double f = rank - static_cast<double>(lo);
  return samples[lo] + f * (samples[hi] - samples[lo]);
}

TimingStats computeStats(std::vector<double> samples) {
  TimingStats s;
  s.count = samples.size();
  if (samples.empty()) return s;
  std::sort(samples.begin(), samples.end());
  s.min = samples.front();
  s.max = samples.back();
  s.median = percentile(samples, 50);
  s.p95 = percentile(samples, 95);
  s.mean = std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(s.count);
  double ss = 0;
  for (double v : samples) ss += (v - s.mean) * (v - s.mean);
  s.stddev = s.count > 1 ? std::sqrt(ss / static_cast<double>(s.count - 1)) : 0.0;
  return s;
}

double threadCpuMs() {
  timespec ts{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0) return 0;
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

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

std::vector<double> timeRuns(const std::function<void()>& fn, int runs, int warmup) {
  for (int i = 0; i < warmup; ++i) fn();
  std::vector<double> ms;
  ms.reserve(static_cast<std::size_t>(std::max(runs, 0)));
  for (int i = 0; i < runs; ++i) {
    Stopwatch sw;
    fn();
    ms.push_back(sw.elapsedMs());
  }
  return ms;
}

// ---- memory -------------------------------------------------------------------------------

namespace {
double statusFieldMb(const char* key) {
  std::ifstream in("/proc/self/status");
  if (!in) return -1;
  std::string line;
  const std::size_t keyLen = std::strlen(key);
  while (std::getline(in, line)) {
    if (line.compare(0, keyLen, key) == 0 && line.size() > keyLen && line[keyLen] == ':') {
      std::istringstream ls(line.substr(keyLen + 1));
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

// ---- formatting ---------------------------------------------------------------------------

std::string formatNumber(double value, int decimals) {
  if (!std::isfinite(value)) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(decimals) << value;
  return os.str();
}

Table::Table(std::vector<std::string> headers, std::string title)
    : title_(std::move(title)), headers_(std::move(headers)) {}

void Table::addRow(std::vector<std::string> cells) {
  cells.resize(headers_.size());
  rows_.push_back(std::move(cells));
}

void Table::addSeparator() { rows_.emplace_back(); }

namespace {
bool looksNumeric(const std::string& s) {
  if (s.empty()) return false;
  char c = s[0];
  return (c >= '0' && c <= '9') || ((c == '-' || c == '+' || c == '.') && s.size() > 1) ||
         s == "-";
}
}  // namespace

void Table::print(std::ostream& os) const {
  std::vector<std::size_t> width(headers_.size(), 0);
  for (std::size_t c = 0; c < headers_.size(); ++c) width[c] = headers_[c].size();
  for (const auto& r : rows_)
    for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  std::size_t total = 0;
  for (std::size_t w : width) total += w + 2;
  if (!title_.empty()) os << title_ << "\n";
  auto line = [&] { os << std::string(total > 2 ? total - 2 : total, '-') << "\n"; };
  for (std::size_t c = 0; c < headers_.size(); ++c)
    os << std::left << std::setw(static_cast<int>(width[c])) << headers_[c]
       << (c + 1 < headers_.size() ? "  " : "");
  os << "\n";
  line();
  for (const auto& r : rows_) {
    if (r.empty()) { line(); continue; }
    for (std::size_t c = 0; c < r.size(); ++c) {
      if (c > 0 && looksNumeric(r[c])) os << std::right; else os << std::left;
      os << std::setw(static_cast<int>(width[c])) << r[c] << (c + 1 < r.size() ? "  " : "");
    }
    os << "\n";
  }
  os << std::left;
}

std::string Table::str() const {
  std::ostringstream os;
  print(os);
  return os.str();
}

void printGoals(std::ostream& os, const std::vector<Goal>& goals, const std::string& title) {
  bool cpu = false;
  for (const auto& g : goals) cpu = cpu || g.measured_cpu == g.measured_cpu;
  std::vector<std::string> headers = {"goal", "measured", "limit", "result"};
  if (cpu) headers = {"goal", "measured (wall)", "limit", "result", "CPU time", "result (CPU)"};
  Table t(headers, title);
  for (const auto& g : goals) {
    const int decimals = g.unit.empty() ? 0 : 2;  // unitless goals are counts
    std::vector<std::string> row = {
        g.name, formatNumber(g.measured, decimals) + " " + g.unit,
        std::string(g.higher_is_better ? ">= " : "<= ") + formatNumber(g.limit, decimals) + " " +
            g.unit,
        g.met() ? "met" : "NOT MET"};
    if (cpu) {
      const bool has = g.measured_cpu == g.measured_cpu;
      row.push_back(has ? formatNumber(g.measured_cpu, decimals) + " " + g.unit : "");
      row.push_back(has ? (g.metCpu() ? "met" : "NOT MET") : "");
    }
    t.addRow(row);
  }
  t.print(os);
}

// ---- JSON ---------------------------------------------------------------------------------

JsonValue::JsonValue(bool b) : kind_(Kind::Bool), bool_(b) {}
JsonValue::JsonValue(double d) : kind_(Kind::Number), number_(d) {}
JsonValue::JsonValue(int i) : kind_(Kind::Number), number_(i) {}
JsonValue::JsonValue(long i) : kind_(Kind::Number), number_(static_cast<double>(i)) {}
JsonValue::JsonValue(long long i) : kind_(Kind::Number), number_(static_cast<double>(i)) {}
JsonValue::JsonValue(unsigned long long i)
    : kind_(Kind::Number), number_(static_cast<double>(i)) {}
JsonValue::JsonValue(unsigned long i) : kind_(Kind::Number), number_(static_cast<double>(i)) {}
JsonValue::JsonValue(const char* s) : kind_(Kind::String), string_(s) {}
JsonValue::JsonValue(std::string s) : kind_(Kind::String), string_(std::move(s)) {}

JsonValue JsonValue::array() {
  JsonValue v;
  v.kind_ = Kind::Array;
  return v;
}

JsonValue JsonValue::object() {
  JsonValue v;
  v.kind_ = Kind::Object;
  return v;
}

JsonValue& JsonValue::set(const std::string& key, JsonValue value) {
  (*this)[key] = std::move(value);
  return *this;
}

JsonValue& JsonValue::push(JsonValue value) {
  if (kind_ == Kind::Null) kind_ = Kind::Array;
  items_.push_back(std::move(value));
  return *this;
}

JsonValue& JsonValue::operator[](const std::string& key) {
  if (kind_ == Kind::Null) kind_ = Kind::Object;
  for (auto& [k, v] : members_)
    if (k == key) return v;
  members_.emplace_back(key, JsonValue());
  return members_.back().second;
}

namespace {
void writeString(std::string& out, const std::string& s) {
  out += '"';
  for (char ch : s) {
    auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  out += '"';
}
}  // namespace

void JsonValue::write(std::string& out, int indent, int level) const {
  auto newline = [&](int lvl) {
    if (indent > 0) {
      out += '\n';
      out.append(static_cast<std::size_t>(indent * lvl), ' ');
    }
  };
  switch (kind_) {
    case Kind::Null: out += "null"; break;
    case Kind::Bool: out += bool_ ? "true" : "false"; break;
    case Kind::Number: {
      if (!std::isfinite(number_)) { out += "null"; break; }
      char buf[32];
      if (number_ == std::floor(number_) && std::fabs(number_) < 1e15)
        std::snprintf(buf, sizeof buf, "%.0f", number_);
      else
        std::snprintf(buf, sizeof buf, "%.9g", number_);
      out += buf;
      break;
    }
    case Kind::String: writeString(out, string_); break;
    case Kind::Array:
      out += '[';
      for (std::size_t i = 0; i < items_.size(); ++i) {
        if (i) out += ',';
        newline(level + 1);
        items_[i].write(out, indent, level + 1);
      }
      if (!items_.empty()) newline(level);
      out += ']';
      break;
    case Kind::Object:
      out += '{';
      for (std::size_t i = 0; i < members_.size(); ++i) {
        if (i) out += ',';
        newline(level + 1);
        writeString(out, members_[i].first);
        out += indent > 0 ? ": " : ":";
        members_[i].second.write(out, indent, level + 1);
      }
      if (!members_.empty()) newline(level);
      out += '}';
      break;
  }
}

std::string JsonValue::dump(int indent) const {
  std::string out;
  write(out, indent, 0);
  return out;
}

JsonValue toJson(const TimingStats& s) {
  JsonValue o = JsonValue::object();
  o.set("count", static_cast<unsigned long long>(s.count));
  o.set("median", s.median);
  o.set("p95", s.p95);
  o.set("mean", s.mean);
  o.set("min", s.min);
  o.set("max", s.max);
  o.set("stddev", s.stddev);
  return o;
}

JsonValue toJson(const Goal& g) {
  JsonValue o = JsonValue::object();
  o.set("name", g.name);
  o.set("measured", g.measured);
  o.set("limit", g.limit);
  o.set("unit", g.unit);
  o.set("higher_is_better", g.higher_is_better);
  o.set("met", g.met());
  if (g.measured_cpu == g.measured_cpu) {
    o.set("measured_cpu", g.measured_cpu);
    o.set("met_cpu", g.metCpu());
  }
  return o;
}

// ---- arguments ----------------------------------------------------------------------------

ArgParser::ArgParser(std::vector<std::string> flags, std::vector<std::string> options)
    : flags_(std::move(flags)), options_(std::move(options)) {}

bool ArgParser::parse(const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && (std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.'))) {
      std::string name = a, inlineValue;
      bool hasInline = false;
      if (auto eq = a.find('='); eq != std::string::npos) {
        name = a.substr(0, eq);
        inlineValue = a.substr(eq + 1);
        hasInline = true;
      }
      if (std::find(flags_.begin(), flags_.end(), name) != flags_.end()) {
        values_[name] = "1";
      } else if (std::find(options_.begin(), options_.end(), name) != options_.end()) {
        if (hasInline) {
          values_[name] = inlineValue;
        } else if (i + 1 < args.size()) {
          values_[name] = args[++i];
        } else {
          error_ = "option " + name + " needs a value";
          return false;
        }
      } else {
        error_ = "unknown option '" + a + "'";
        return false;
      }
    } else {
      positional_.push_back(a);
    }
  }
  return true;
}

bool ArgParser::has(const std::string& name) const { return values_.count(name) > 0; }

std::string ArgParser::value(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

bool ArgParser::intValue(const std::string& name, int fallback, int& out) {
  auto it = values_.find(name);
  if (it == values_.end()) { out = fallback; return true; }
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(it->second.c_str(), &end, 10);
  if (errno != 0 || end == it->second.c_str() || *end != '\0' || v < -2147483647L ||
      v > 2147483647L) {
    error_ = "option " + name + " needs an integer, got '" + it->second + "'";
    return false;
  }
  out = static_cast<int>(v);
  return true;
}

bool ArgParser::doubleValue(const std::string& name, double fallback, double& out) {
  auto it = values_.find(name);
  if (it == values_.end()) { out = fallback; return true; }
  char* end = nullptr;
  double v = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0' || !std::isfinite(v)) {
    error_ = "option " + name + " needs a number, got '" + it->second + "'";
    return false;
  }
  out = v;
  return true;
}

}  // namespace heed::bench
