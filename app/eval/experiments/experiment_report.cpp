// An experiment report as text (tables, then the goals of core/README.md §11) and as JSON.
#include <algorithm>
#include <ostream>
#include <sstream>

#include "app/eval/experiments/eval_common.h"

namespace heed::app::eval {

namespace {

void printGoalLines(std::ostream& o, const std::vector<Goal>& goals) {
  o << "\n  goals (core/README.md §11):\n";
  std::size_t w = 0;
  for (const auto& g : goals) w = std::max(w, displayWidth(g.name));
  int met = 0;
  for (const auto& g : goals) {
    met += g.met();
    o << "    " << pad(g.name, w, false) << "  "
      << pad(formatNumber(g.measured, 1) + " " + g.unit, 10, true) << "  goal "
      << pad(g.limitText(), 10, false) << "  " << (g.met() ? "met" : "NOT MET") << "\n";
  }
  o << "    " << met << "/" << goals.size() << " goals met\n";
}
}  // namespace

ExperimentReport newReport(const robot::sim::Scenario& sc, std::string title,
                           std::string protocol) {
  ExperimentReport r;
  r.scenario = sc.name;
  r.experiment = sc.experiment;
  r.title = std::move(title);
  r.protocol = std::move(protocol);
  return r;
}

Goal specGoal(std::string name, double measured, double limit, std::string unit,
              bool higher_is_better) {
  Goal g{std::move(name), measured, limit, std::move(unit), higher_is_better};
  g.decimals = 0;
  return g;
}

std::string formatReportText(const ExperimentReport& r) {
  std::ostringstream o;
  o << "== " << r.scenario << " — " << r.title << " ==\n";
  if (r.status != "ok") {
    o << "  " << r.status << ": " << r.message << "\n\n";
    return o.str();
  }
  if (!r.protocol.empty()) o << "  protocol: " << r.protocol << "\n";
  for (const auto& t : r.tables) {
    o << "\n";
    t.print(o, 2);
  }
  if (!r.goals.empty()) printGoalLines(o, r.goals);
  o << "  (" << r.runs << " runs, " << r.frames << " frames, " << formatNumber(r.wall_seconds, 1)
    << " s)\n\n";
  return o.str();
}

Json reportsJson(const std::vector<ExperimentReport>& reports, double total_seconds) {
  Json experiments = Json::array();
  for (const auto& r : reports) {
    Json tables = Json::object();
    for (const auto& t : r.tables) tables[t.name] = t.toJson();
    experiments.push_back({{"scenario", r.scenario},
                           {"experiment", r.experiment},
                           {"title", r.title},
                           {"status", r.status},
                           {"message", r.message},
                           {"protocol", r.protocol},
                           {"runs", r.runs},
                           {"frames", r.frames},
                           {"wall_seconds", r.wall_seconds},
                           {"tables", std::move(tables)},
                           {"goals", toJson(r.goals)}});
  }
  return {{"wall_seconds", total_seconds}, {"experiments", std::move(experiments)}};
}

void printReportsJson(std::ostream& os, const std::vector<ExperimentReport>& reports,
                      double total_seconds) {
  printJson(os, reportsJson(reports, total_seconds), 6);
}

}  // namespace heed::app::eval
