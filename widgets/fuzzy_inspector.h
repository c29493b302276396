#pragma once
// Why the selected person got their interest: each input's membership functions with the
// current value on them, the rule table with every rule's firing strength (sortable, bars,
// the share of rules that fire), the clipped consequents, the aggregated output set with its
// centroid, and interest over time for everyone (the selected person bold). Fed the rule
// base (EngineSpec) and each frame's interest reports on the GUI thread.
#include <map>
#include <vector>

#include <QWidget>

#include "core/fuzzy/engine_spec.h"
#include "core/interest/interest_report.h"

class QCheckBox;
class QLabel;
class QSortFilterProxyModel;
class QTableView;
class QVBoxLayout;

namespace heed::widgets {

class InterestHistoryChart;
class MembershipPlot;
class OutputSetPlot;
class RuleTableModel;

class FuzzyInspector : public QWidget {
  Q_OBJECT
 public:
  explicit FuzzyInspector(QWidget* parent = nullptr);

  // Units shown on the input axes, by variable name (interest.fll's by default).
  void setUnits(const std::map<QString, QString>& units) { units_ = units; }
  int selectedPerson() const { return selected_; }
  const std::vector<MembershipPlot*>& inputPlots() const { return inputs_; }
  OutputSetPlot* outputPlot() const { return output_; }
  RuleTableModel* rules() const { return rules_; }
  QTableView* ruleTable() const { return table_; }
  InterestHistoryChart* history() const { return history_; }
  QString summary() const;  // the headline text

 public slots:
  void setSystem(const heed::core::fuzzy::EngineSpec& spec);
  // One frame's reports (one per confirmed person): extends every person's history and shows
  // the selected person's reasoning.
  void setReports(double stamp, const std::vector<heed::core::InterestReport>& reports);
  void selectPerson(int track_id);

 private:
  void showReport(const core::InterestReport* report);
  void rebuildInputs();

  core::fuzzy::EngineSpec spec_;
  std::vector<core::InterestReport> reports_;
  std::map<QString, QString> units_;
  int selected_ = -1;
  QLabel* title_;
  QLabel* share_;
  QVBoxLayout* input_box_;
  std::vector<MembershipPlot*> inputs_;
  OutputSetPlot* output_;
  RuleTableModel* rules_;
  QSortFilterProxyModel* proxy_;
  QTableView* table_;
  QCheckBox* firing_only_;
  InterestHistoryChart* history_;
};

}  // namespace heed::widgets
