#include "widgets/rule_table_model.h"

#include <algorithm>

#include <QApplication>
#include <QPainter>

namespace heed::widgets {

RuleTableModel::RuleTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void RuleTableModel::setRules(const std::vector<core::fuzzy::RuleTrace>& rules) {
  const bool same = rules.size() == rules_.size() &&
                    std::equal(rules.begin(), rules.end(), rules_.begin(),
                               [](const auto& a, const auto& b) { return a.text == b.text; });
  if (!same) {
    beginResetModel();
    rules_ = rules;
    endResetModel();
    return;
  }
  rules_ = rules;
  if (!rules_.empty()) emit dataChanged(index(0, Firing), index(rowCount() - 1, Firing));
}

int RuleTableModel::activeRules(double threshold) const {
  return static_cast<int>(std::count_if(rules_.begin(), rules_.end(),
                                        [&](const auto& r) { return r.firing > threshold; }));
}

int RuleTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rules_.size());
}

int RuleTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant RuleTableModel::data(const QModelIndex& index, int role) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid)) return {};
  const auto& r = rules_[size_t(index.row())];
  const int c = index.column();
  if (role == Qt::DisplayRole) {
    if (c == Number) return index.row() + 1;
    if (c == Rule) return QString::fromStdString(r.text);
    if (c == Firing) return QString::number(r.firing, 'f', 3);
  }
  if (role == SortRole) {
    if (c == Number) return index.row();
    if (c == Rule) return QString::fromStdString(r.text);
    if (c == Firing) return r.firing;
  }
  if (role == Qt::UserRole && c == Firing) return r.firing;
  if (role == Qt::ForegroundRole && r.firing <= 0) return QColor(140, 140, 140);
  return {};
}

QVariant RuleTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Number: return tr("#");
    case Rule: return tr("Rule");
    case Firing: return tr("Firing");
    default: return {};
  }
}

void FiringBarDelegate::paint(QPainter* p, const QStyleOptionViewItem& option, const QModelIndex& index) const {
  QStyleOptionViewItem o(option);
  initStyleOption(&o, index);
  o.text.clear();
  const QStyle* style = o.widget ? o.widget->style() : QApplication::style();
  style->drawControl(QStyle::CE_ItemViewItem, &o, p, o.widget);
  const double firing = std::clamp(index.data(Qt::UserRole).toDouble(), 0.0, 1.0);
  const QRectF cell = QRectF(option.rect).adjusted(3, 3, -3, -3);
  p->save();
  p->setPen(Qt::NoPen);
  p->setBrush(QColor(0, 0, 0, 25));
  p->drawRect(cell);
  p->setBrush(QColor(44, 160, 44, firing > 0 ? 200 : 0));
  p->drawRect(QRectF(cell.left(), cell.top(), cell.width() * firing, cell.height()));
  p->setPen(option.palette.color(QPalette::Text));
  p->drawText(cell.adjusted(4, 0, -4, 0), Qt::AlignVCenter | Qt::AlignRight, QString::number(firing, 'f', 3));
  p->restore();
}

QSize FiringBarDelegate::sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const {
  return QStyledItemDelegate::sizeHint(option, index).expandedTo(QSize(110, 20));
}

}  // namespace heed::widgets
