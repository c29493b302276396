#pragma once
// The rules of one fuzzy evaluation as a table: number, rule text, firing strength (drawn as
// a bar by FiringBarDelegate). SortRole sorts numbers as numbers. Rows are replaced only when
// the rule base changes; a new trace of the same rules updates the strengths in place, so a
// sorted view keeps its order without flicker. GUI thread only.
#include <vector>

#include <QAbstractTableModel>
#include <QStyledItemDelegate>

#include "core/fuzzy/fuzzy_trace.h"

namespace heed::widgets {

class RuleTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { Number, Rule, Firing, ColumnCount };
  static constexpr int SortRole = Qt::UserRole + 1;

  explicit RuleTableModel(QObject* parent = nullptr);
  void setRules(const std::vector<core::fuzzy::RuleTrace>& rules);
  int activeRules(double threshold = 1e-9) const;  // rules that fire at all
  int ruleCount() const { return static_cast<int>(rules_.size()); }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

 private:
  std::vector<core::fuzzy::RuleTrace> rules_;
};

// Paints a firing strength ∈ [0, 1] as a horizontal bar with its value.
class FiringBarDelegate : public QStyledItemDelegate {
  Q_OBJECT
 public:
  using QStyledItemDelegate::QStyledItemDelegate;
  void paint(QPainter* painter, const QStyleOptionViewItem& option, const QModelIndex& index) const override;
  QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override;
};

}  // namespace heed::widgets
