#include "widgets/rule_table_model.h"

#include <algorithm>
#include <sstream>

#include <QApplication>
#include <QPainter>

namespace heed::widgets {

bool parseConjunctive(const std::string& text, ConjunctiveRule& out) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  out = {};
  size_t i = 0;
  if (words.empty() || words[i++] != "if") return false;
  // One "V is [hedges] T" group: returns false at anything unexpected.
  auto group = [&](std::pair<std::string, std::string>& g, const char* end_word) {
    if (i + 2 >= words.size() + 1 || i + 1 >= words.size() || words[i + 1] != "is") return false;
    g.first = words[i];
    i += 2;
    while (i < words.size() && words[i] != "and" && (!end_word || words[i] != end_word)) {
      if (words[i] == "or" || words[i] == "with" ||
          words[i].find_first_of("()") != std::string::npos)
        return false;
      g.second += (g.second.empty() ? "" : " ") + words[i++];
    }
    return !g.second.empty();
  };
  while (true) {
    std::pair<std::string, std::string> g;
    if (!group(g, "then")) return false;
    out.antecedent.push_back(g);
    if (i >= words.size()) return false;
    if (words[i++] == "then") break;
  }
  if (!group(out.consequent, nullptr)) return false;
  return i == words.size();
}

RuleTableModel::RuleTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void RuleTableModel::setRules(const std::vector<core::fuzzy::RuleTrace>& rules) {
  const bool same = rules.size() == rules_.size() &&
                    std::equal(rules.begin(), rules.end(), rules_.begin(),
                               [](const auto& a, const auto& b) { return a.text == b.text; });
  if (!same) {
    beginResetModel();
    rules_ = rules;
    split();
    endResetModel();
    return;
  }
  rules_ = rules;
  if (!rules_.empty()) emit dataChanged(index(0, Firing), index(rowCount() - 1, Firing));
}

void RuleTableModel::split() {
  variables_.clear();
  cells_.clear();
  std::vector<ConjunctiveRule> parsed(rules_.size());
  QStringList inputs, outputs;
  for (size_t r = 0; r < rules_.size(); ++r) {
    if (!parseConjunctive(rules_[r].text, parsed[r])) return;  // one text column
    for (const auto& [v, t] : parsed[r].antecedent)
      if (!inputs.contains(QString::fromStdString(v))) inputs << QString::fromStdString(v);
    if (!outputs.contains(QString::fromStdString(parsed[r].consequent.first)))
      outputs << QString::fromStdString(parsed[r].consequent.first);
  }
  if (outputs.size() != 1) return;
  variables_ = inputs + outputs;
  for (const auto& p : parsed) {
    QStringList row;
    for (const QString& v : inputs) {
      const auto it = std::find_if(p.antecedent.begin(), p.antecedent.end(), [&](const auto& g) {
        return QString::fromStdString(g.first) == v;
      });
      row << (it == p.antecedent.end() ? QString() : QString::fromStdString(it->second));
    }
    row << QString::fromStdString(p.consequent.second);
    cells_.push_back(row);
  }
}

int RuleTableModel::activeRules(double threshold) const {
  return static_cast<int>(std::count_if(rules_.begin(), rules_.end(),
                                        [&](const auto& r) { return r.firing > threshold; }));
}

int RuleTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rules_.size());
}

int RuleTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0
                          : FirstRuleColumn + std::max<int>(1, static_cast<int>(variables_.size()));
}

QVariant RuleTableModel::ruleCell(int row, int column) const {
  const int k = column - FirstRuleColumn;
  if (variables_.isEmpty()) return QString::fromStdString(rules_[size_t(row)].text);
  return cells_[size_t(row)].value(k);
}

QVariant RuleTableModel::data(const QModelIndex& index, int role) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
    return {};
  const auto& r = rules_[size_t(index.row())];
  const int c = index.column();
  switch (role) {
    case Qt::DisplayRole:
      if (c == Number) return index.row() + 1;
      if (c == Firing) return QString::number(r.firing, 'f', 3);
      return ruleCell(index.row(), c);
    case SortRole:
      if (c == Number) return index.row();
      if (c == Firing) return r.firing;
      return ruleCell(index.row(), c);
    case Qt::UserRole:
      return c == Firing ? QVariant(r.firing) : QVariant();
    case Qt::ToolTipRole:
      return QString::fromStdString(r.text);
    case Qt::ForegroundRole:
      return r.firing <= 0 ? QVariant(QColor(140, 140, 140)) : QVariant();
    case Qt::FontRole:
      if (c == columnCount() - 1 && splitIntoVariables()) {
        QFont f;
        f.setBold(true);  // the consequent
        return f;
      }
      return {};
    default:
      return {};
  }
}

QVariant RuleTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  if (section == Number) return tr("#");
  if (section == Firing) return tr("Firing");
  if (variables_.isEmpty()) return tr("Rule");
  const int k = section - FirstRuleColumn;
  if (k == variables_.size() - 1) return QStringLiteral("→ %1").arg(variables_.back());
  return variables_.value(k);
}

void FiringBarDelegate::paint(QPainter* p, const QStyleOptionViewItem& option,
                              const QModelIndex& index) const {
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
  p->drawText(cell.adjusted(4, 0, -4, 0), Qt::AlignVCenter | Qt::AlignRight,
              QString::number(firing, 'f', 3));
  p->restore();
}

QSize FiringBarDelegate::sizeHint(const QStyleOptionViewItem& option,
                                  const QModelIndex& index) const {
  return QStyledItemDelegate::sizeHint(option, index).expandedTo(QSize(110, 20));
}

}  // namespace heed::widgets
