#pragma once
// Shared helpers of the heed-bench sub-commands: timing statistics over repeated runs,
// allocation counting, peak resident memory, goal checks and table / JSON output.
//
// Allocation counting: bench_support.cpp replaces the global operator new family and
// interposes the C allocation functions (malloc, calloc, realloc, posix_memalign,
// aligned_alloc, memalign), so every heap allocation of the heed-bench process — C++ objects,
// std containers and cv::Mat buffers (OpenCV allocates through posix_memalign) — is counted.
// Counters are kept per thread (thread-local) and for the whole process (atomic).
// Allocations made while a heed::core::ExternalCallScope is open on the thread (inside
// OpenCV's StereoSGBM::compute and CascadeClassifier::detectMultiScale, which allocate on
// every call) are also counted apart, so heed's own allocations are the difference.
//
// Threading: the counters are safe from any thread. Stopwatch, Table, JsonValue and
// ArgParser are plain values: use each from one thread at a time.
#include <chrono>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace heed::bench {

// ---- timing -------------------------------------------------------------------------------

// Wall-clock stopwatch on std::chrono::steady_clock, in milliseconds.
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  void restart() { start_ = std::chrono::steady_clock::now(); }
  double elapsedMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
        .count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

// CPU time consumed by the calling thread (CLOCK_THREAD_CPUTIME_ID), in milliseconds. Unlike
// wall time it does not grow while the thread waits for a core on a loaded machine.
double threadCpuMs();

class CpuStopwatch {
 public:
  CpuStopwatch() : start_(threadCpuMs()) {}
  double elapsedMs() const { return threadCpuMs() - start_; }

 private:
  double start_;
};

// 1-minute load average (/proc/loadavg; -1 if unknown) and the number of online CPUs.
double loadAverage();
int onlineCpus();

// Summary of a set of samples (any unit; the benchmarks use ms). Percentiles use linear
// interpolation between order statistics (numpy's default), so the median of an even count
// is the mean of the two middle values.
struct TimingStats {
  std::size_t count = 0;
  double median = 0, p95 = 0, mean = 0, min = 0, max = 0, stddev = 0;
};

TimingStats computeStats(std::vector<double> samples);
double percentile(std::vector<double> samples, double p);  // p in [0, 100]

// Runs fn warmup times unmeasured, then runs times measured; returns the ms per run.
std::vector<double> timeRuns(const std::function<void()>& fn, int runs, int warmup = 5);

// ---- allocations --------------------------------------------------------------------------

struct AllocationCounts {
  std::uint64_t allocations = 0;  // calls that returned new memory (new, malloc, ... )
  std::uint64_t bytes = 0;        // bytes requested by those calls
  std::uint64_t external_allocations = 0;  // of those, inside an ExternalCallScope (OpenCV)
  std::uint64_t external_bytes = 0;
  std::uint64_t ownAllocations() const { return allocations - external_allocations; }  // heed's
};

AllocationCounts threadAllocations();   // the calling thread, since it started
AllocationCounts processAllocations();  // all threads, since the process started

// Counts the calling thread's allocations between construction and count().
class AllocationScope {
 public:
  AllocationScope() : start_(threadAllocations()) {}
  AllocationCounts count() const {
    AllocationCounts now = threadAllocations();
    return {now.allocations - start_.allocations, now.bytes - start_.bytes,
            now.external_allocations - start_.external_allocations,
            now.external_bytes - start_.external_bytes};
  }

 private:
  AllocationCounts start_;
};

// ---- memory -------------------------------------------------------------------------------

// Peak resident set size (VmHWM) and current resident size (VmRSS) of this process from
// /proc/self/status, in MiB; -1 when the file cannot be read (not Linux).
double peakRssMb();
double currentRssMb();

// ---- goals --------------------------------------------------------------------------------

// A budget: measured ≤ limit (or ≥ limit when higher_is_better).
struct Goal {
  std::string name;        // "everything but stereo, 320x240, median"
  double measured = 0;
  double limit = 0;
  std::string unit;        // "ms", "x", "MiB"
  bool higher_is_better = false;
  // Optional second measurement in thread CPU time (NaN when not measured), shown beside
  // the wall-clock one so that results on a loaded machine can be judged.
  double measured_cpu = std::numeric_limits<double>::quiet_NaN();
  bool met() const { return higher_is_better ? measured >= limit : measured <= limit; }
  bool metCpu() const {
    return measured_cpu == measured_cpu &&
           (higher_is_better ? measured_cpu >= limit : measured_cpu <= limit);
  }
};

// ---- formatting ---------------------------------------------------------------------------

std::string formatNumber(double value, int decimals = 2);

// Fixed-width text table: columns sized to their widest cell, numbers right-aligned.
class Table {
 public:
  explicit Table(std::vector<std::string> headers, std::string title = {});
  void addRow(std::vector<std::string> cells);
  void addSeparator();
  void print(std::ostream& os) const;
  std::string str() const;

 private:
  std::string title_;
  std::vector<std::string> headers_;
  std::vector<std::vector<std::string>> rows_;  // an empty row is a separator
};

// Prints goals as a table: goal, measured, limit, met / NOT MET (and the CPU-time columns
// when any goal has measured_cpu).
void printGoals(std::ostream& os, const std::vector<Goal>& goals, const std::string& title);

// A small JSON value for machine output (objects keep insertion order). Non-finite numbers
// are written as null.
class JsonValue {
 public:
  enum class Kind { Null, Bool, Number, String, Array, Object };

  JsonValue() = default;  // null
  JsonValue(bool b);                // NOLINT(google-explicit-constructor)
  JsonValue(double d);              // NOLINT
  JsonValue(int i);                 // NOLINT
  JsonValue(long i);                // NOLINT
  JsonValue(long long i);           // NOLINT
  JsonValue(unsigned long long i);  // NOLINT
  JsonValue(unsigned long i);       // NOLINT
  JsonValue(const char* s);         // NOLINT
  JsonValue(std::string s);         // NOLINT

  static JsonValue array();
  static JsonValue object();

  Kind kind() const { return kind_; }
  // Object: sets (or replaces) key. Turns a null value into an object.
  JsonValue& set(const std::string& key, JsonValue value);
  // Array: appends. Turns a null value into an array.
  JsonValue& push(JsonValue value);
  // Object member (inserted as null when missing).
  JsonValue& operator[](const std::string& key);

  std::string dump(int indent = 2) const;

 private:
  void write(std::string& out, int indent, int level) const;

  Kind kind_ = Kind::Null;
  bool bool_ = false;
  double number_ = 0;
  std::string string_;
  std::vector<JsonValue> items_;
  std::vector<std::pair<std::string, JsonValue>> members_;
};

JsonValue toJson(const TimingStats& s);  // {count, median, p95, mean, min, max, stddev}
JsonValue toJson(const Goal& g);  // {name, measured, limit, unit, met[, measured_cpu, met_cpu]}

// ---- arguments ----------------------------------------------------------------------------

// Minimal "--flag" / "--key value" parser for sub-commands. Unknown options are an error
// that names them, so a typo is not silently ignored.
class ArgParser {
 public:
  // flags: options without a value (e.g. "--json"); options: with a value (e.g. "--frames").
  ArgParser(std::vector<std::string> flags, std::vector<std::string> options);
  // Returns false and sets error() on an unknown option or a missing value.
  bool parse(const std::vector<std::string>& args);
  const std::string& error() const { return error_; }

  bool has(const std::string& name) const;  // flag given or option given
  std::string value(const std::string& name, const std::string& fallback = {}) const;
  // Integer / double option; returns false with error() set when not a number.
  bool intValue(const std::string& name, int fallback, int& out);
  bool doubleValue(const std::string& name, double fallback, double& out);
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::vector<std::string> flags_, options_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
  std::string error_;
};

}  // namespace heed::bench
