#include "app/common/goals.h"

#include <ostream>

#include "app/common/report_table.h"

namespace heed::app {

namespace {
int shownDecimals(const Goal& g) { return g.decimals >= 0 ? g.decimals : g.unit.empty() ? 0 : 2; }
std::string withUnit(const std::string& number, const std::string& unit) {
  return unit.empty() ? number : number + " " + unit;
}
}  // namespace

std::string Goal::limitText() const {
  return std::string(higher_is_better ? "≥ " : "≤ ") +
         withUnit(formatNumber(limit, shownDecimals(*this)), unit);
}

Json toJson(const Goal& g) {
  Json o = {{"name", g.name},
            {"measured", g.measured},
            {"limit", g.limit},
            {"unit", g.unit},
            {"higher_is_better", g.higher_is_better},
            {"goal", g.limitText()},
            {"met", g.met()}};
  if (g.hasCpu()) {
    o["measured_cpu"] = g.measured_cpu;
    o["met_cpu"] = g.metCpu();
  }
  return o;
}

Json toJson(const std::vector<Goal>& goals) {
  Json a = Json::array();
  for (const auto& g : goals) a.push_back(toJson(g));
  return a;
}

void printGoals(std::ostream& os, const std::vector<Goal>& goals, const std::string& title) {
  bool cpu = false;
  for (const auto& g : goals) cpu = cpu || g.hasCpu();
  std::vector<std::string> headers = {"goal", "measured", "limit", "result"};
  if (cpu) headers = {"goal", "measured (wall)", "limit", "result", "CPU time", "result (CPU)"};
  ReportTable t(headers, title);
  for (const auto& g : goals) {
    const int decimals = shownDecimals(g);
    std::vector<std::string> row = {g.name, withUnit(formatNumber(g.measured, decimals), g.unit),
                                    g.limitText(), g.met() ? "met" : "NOT MET"};
    if (cpu) {
      row.push_back(g.hasCpu() ? withUnit(formatNumber(g.measured_cpu, decimals), g.unit) : "");
      row.push_back(g.hasCpu() ? (g.metCpu() ? "met" : "NOT MET") : "");
    }
    t.addRow(row);
  }
  t.print(os);
}

}  // namespace heed::app
