#pragma once
// The rules of one fuzzy evaluation as a table: number, firing strength (drawn as a bar by
// FiringBarDelegate), then the rule. Rule bases of plain conjunctions ("if A is X and B is Y
// then C is Z", as interest.fll) get one column per variable, short enough to read whole and
// sortable per variable; other rules one text column. SortRole sorts numbers as numbers.
// A new trace of the same rules only updates the strengths, so a sorted view keeps its order.
// GUI thread only.
#include <string>
#include <vector>

#include <QAbstractTableModel>
#include <QStringList>
#include <QStyledItemDelegate>

#include "core/fuzzy/fuzzy_trace.h"

namespace heed::widgets {

// A rule "if V1 is T1 and … then O is T" split into (variable, term) pairs, hedges kept with
// the term. False for anything else (or, parentheses, weights, several consequents).
struct ConjunctiveRule {
  std::vector<std::pair<std::string, std::string>> antecedent;
  std::pair<std::string, std::string> consequent;
};
bool parseConjunctive(const std::string& text, ConjunctiveRule& out);

class RuleTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { Number, Firing, FirstRuleColumn };
  static constexpr int SortRole = Qt::UserRole + 1;

  explicit RuleTableModel(QObject* parent = nullptr);
  void setRules(const std::vector<core::fuzzy::RuleTrace>& rules);
  int activeRules(double threshold = 1e-9) const;  // rules that fire at all
  int ruleCount() const { return static_cast<int>(rules_.size()); }
  bool splitIntoVariables() const { return !variables_.isEmpty(); }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  void split();  // fills variables_ and cells_ when every rule is a plain conjunction
  QVariant ruleCell(int row, int column) const;

  std::vector<core::fuzzy::RuleTrace> rules_;
  QStringList variables_;           // the antecedent variables, then the output's
  std::vector<QStringList> cells_;  // per rule: the term of each variable ("" = not used)
};

// Paints a firing strength ∈ [0, 1] as a horizontal bar with its value.
class FiringBarDelegate : public QStyledItemDelegate {
  Q_OBJECT
 public:
  using QStyledItemDelegate::QStyledItemDelegate;
  void paint(QPainter* painter, const QStyleOptionViewItem& option,
             const QModelIndex& index) const override;
  QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override;
};

}  // namespace heed::widgets
