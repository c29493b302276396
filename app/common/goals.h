#pragma once
// A goal of core/README.md §11–12 or an issue: a measured figure against a limit (≤, or ≥
// when higher is better), optionally measured a second time in thread CPU time so that a
// result on a loaded machine can be judged. A missing measurement (NaN) never meets its goal. Plain
// values.
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include "app/common/json_output.h"

namespace heed::app {

struct Goal {
  std::string name;  // "everything but stereo, 320x240, median"
  double measured = 0;
  double limit = 0;
  std::string unit;  // "ms", "%", "x", "MiB"; empty for counts
  bool higher_is_better = false;
  double measured_cpu = std::numeric_limits<double>::quiet_NaN();
  int decimals = -1;  // of the limit as printed; -1: 2, or 0 for counts (no unit)

  bool met() const { return meets(measured); }
  bool hasCpu() const { return measured_cpu == measured_cpu; }
  bool metCpu() const { return hasCpu() && meets(measured_cpu); }
  // "≥ 98 %", "≤ 2.00 ms"
  std::string limitText() const;

 private:
  bool meets(double v) const { return higher_is_better ? v >= limit : v <= limit; }
};

// {name, measured, limit, unit, higher_is_better, goal, met[, measured_cpu, met_cpu]}
Json toJson(const Goal& g);
Json toJson(const std::vector<Goal>& goals);

// The goals as a table: goal, measured, limit, met / NOT MET (and the CPU-time columns when
// any goal has them).
void printGoals(std::ostream& os, const std::vector<Goal>& goals, const std::string& title);

}  // namespace heed::app
