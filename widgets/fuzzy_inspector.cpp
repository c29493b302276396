#include "widgets/fuzzy_inspector.h"

#include <algorithm>
#include <cmath>

#include <QCheckBox>
#include <QHeaderView>
#include <QLabel>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>

#include "widgets/interest_history_chart.h"
#include "widgets/membership_plot.h"
#include "widgets/output_set_plot.h"
#include "widgets/rule_table_model.h"

namespace heed::widgets {

namespace {

// Hides the rules that do not fire when asked to.
class FiringFilter : public QSortFilterProxyModel {
 public:
  using QSortFilterProxyModel::QSortFilterProxyModel;
  void setFiringOnly(bool on) {
    on_ = on;
    invalidateFilter();
  }

 protected:
  bool filterAcceptsRow(int row, const QModelIndex& parent) const override {
    if (!on_) return true;
    return sourceModel()->index(row, RuleTableModel::Firing, parent).data(Qt::UserRole).toDouble() >
           0;
  }

 private:
  bool on_ = false;
};

}  // namespace

FuzzyInspector::FuzzyInspector(QWidget* parent)
    : QWidget(parent),
      units_(interestUnits()),
      title_(new QLabel(this)),
      share_(new QLabel(this)),
      input_box_(new QVBoxLayout),
      output_(new OutputSetPlot(this)),
      rules_(new RuleTableModel(this)),
      proxy_(new FiringFilter(this)),
      table_(new QTableView(this)),
      firing_only_(new QCheckBox(tr("firing rules only"), this)),
      history_(new InterestHistoryChart(this)) {
  QFont big = title_->font();
  big.setPointSizeF(big.pointSizeF() * 1.2);
  big.setBold(true);
  title_->setFont(big);
  proxy_->setSourceModel(rules_);
  proxy_->setSortRole(RuleTableModel::SortRole);
  table_->setModel(proxy_);
  table_->setSortingEnabled(true);
  table_->sortByColumn(RuleTableModel::Firing, Qt::DescendingOrder);
  table_->setItemDelegateForColumn(RuleTableModel::Firing, new FiringBarDelegate(table_));
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(22);
  // Every term readable: the rule columns take their contents' width (a scroll bar when the
  // pane is narrower), the firing bar a fixed one that holds "0.000"; the last column takes
  // what is left.
  QHeaderView* header = table_->horizontalHeader();
  header->setSectionResizeMode(QHeaderView::ResizeToContents);
  header->setSectionResizeMode(RuleTableModel::Firing, QHeaderView::Fixed);
  header->resizeSection(RuleTableModel::Firing,
                        table_->fontMetrics().horizontalAdvance("0.000") + 16);
  header->setStretchLastSection(true);
  table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setWordWrap(false);
  table_->setTextElideMode(Qt::ElideMiddle);
  connect(firing_only_, &QCheckBox::toggled, this,
          [this](bool on) { static_cast<FiringFilter*>(proxy_)->setFiringOnly(on); });

  auto* plots = new QWidget(this);
  auto* plots_layout = new QVBoxLayout(plots);
  plots_layout->setContentsMargins(0, 0, 0, 0);
  plots_layout->addLayout(input_box_, 3);
  plots_layout->addWidget(output_, 1);
  auto* rules = new QWidget(this);
  auto* rules_layout = new QVBoxLayout(rules);
  rules_layout->setContentsMargins(0, 0, 0, 0);
  auto* rules_top = new QHBoxLayout;
  rules_top->addWidget(share_, 1);
  rules_top->addWidget(firing_only_);
  rules_layout->addLayout(rules_top);
  rules_layout->addWidget(table_, 1);

  auto* across = new QSplitter(Qt::Horizontal, this);
  across->addWidget(plots);
  across->addWidget(rules);
  across->setStretchFactor(0, 2);
  across->setStretchFactor(1, 3);  // the rule table's columns need more than the plots
  across->setSizes({360, 640});
  auto* down = new QSplitter(Qt::Vertical, this);
  down->addWidget(across);
  down->addWidget(history_);
  down->setStretchFactor(0, 3);
  down->setStretchFactor(1, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(title_);
  layout->addWidget(down, 1);
  showReport(nullptr);
}

void FuzzyInspector::setSystem(const core::fuzzy::EngineSpec& spec) {
  spec_ = spec;
  rebuildInputs();
  if (!spec_.outputs.empty()) output_->setVariable(spec_.outputs.front());
  selectPerson(selected_);
}

void FuzzyInspector::rebuildInputs() {
  for (MembershipPlot* p : inputs_) delete p;
  inputs_.clear();
  for (const auto& in : spec_.inputs) {
    auto* plot = new MembershipPlot(this);
    const QString name = QString::fromStdString(in.name);
    plot->setVariable(name, in.minimum, in.maximum, in.terms);
    if (const auto u = units_.find(name); u != units_.end()) plot->setUnit(u->second);
    input_box_->addWidget(plot, 1);
    inputs_.push_back(plot);
  }
}

void FuzzyInspector::setReports(double stamp, const std::vector<core::InterestReport>& reports) {
  reports_ = reports;
  for (const auto& r : reports) history_->addSample(r.track_id, stamp, r.interest);
  selectPerson(selected_);
}

void FuzzyInspector::selectPerson(int track_id) {
  selected_ = track_id;
  history_->selectPerson(track_id);
  const auto it =
      std::find_if(reports_.begin(), reports_.end(),
                   [&](const core::InterestReport& r) { return r.track_id == track_id; });
  showReport(it == reports_.end() ? nullptr : &*it);
}

QString FuzzyInspector::summary() const { return title_->text(); }

void FuzzyInspector::showReport(const core::InterestReport* report) {
  if (!report) {
    title_->setText(
        selected_ < 0 ? tr("No person selected")
                      : tr("Person #%1: no interest yet (not a confirmed person)").arg(selected_));
    for (MembershipPlot* p : inputs_) p->setInput(std::nullopt);
    output_->clearTrace();
    rules_->setRules({});
    share_->clear();
    return;
  }
  const auto& trace = report->trace;
  for (size_t i = 0; i < inputs_.size(); ++i) {
    const auto it = std::find_if(trace.inputs.begin(), trace.inputs.end(), [&](const auto& in) {
      return in.variable == spec_.inputs[i].name;
    });
    inputs_[i]->setInput(it == trace.inputs.end() || std::isnan(it->value)
                             ? std::nullopt
                             : std::optional<double>(it->used));
  }
  if (!trace.outputs.empty()) output_->setTrace(trace.outputs.front());
  rules_->setRules(trace.rules);
  const int active = rules_->activeRules(), total = rules_->ruleCount();
  share_->setText(tr("%1 of %2 rules fire (%3 %)")
                      .arg(active)
                      .arg(total)
                      .arg(total > 0 ? 100.0 * active / total : 0.0, 0, 'f', 0));
  QString title =
      tr("Person #%1: interest %2").arg(report->track_id).arg(report->interest, 0, 'f', 3);
  if (!report->attention_known) title += tr("  (no face attention yet: neutral attention used)");
  title_->setText(title);
}

}  // namespace heed::widgets
