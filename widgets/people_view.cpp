#include "widgets/people_view.h"

#include <QHeaderView>
#include <QItemSelectionModel>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>

#include "widgets/people_model.h"

namespace heed::widgets {

PeopleView::PeopleView(PeopleModel* model, QWidget* parent)
    : QWidget(parent),
      model_(model),
      proxy_(new QSortFilterProxyModel(this)),
      table_(new QTableView(this)) {
  proxy_->setSourceModel(model);
  proxy_->setSortRole(PeopleModel::SortRole);
  proxy_->setDynamicSortFilter(true);
  table_->setModel(proxy_);
  table_->setSortingEnabled(true);
  table_->sortByColumn(PeopleModel::Interest, Qt::DescendingOrder);  // the likeliest user first
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setIconSize(QSize(40, 40));
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(44);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(table_);
  connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
          [this] { selectionChanged(); });
  connect(proxy_, &QAbstractItemModel::rowsInserted, this, [this] { reselect(); });
  connect(proxy_, &QAbstractItemModel::layoutChanged, this, [this] { reselect(); });
}

void PeopleView::selectionChanged() {
  const QModelIndexList rows = table_->selectionModel()->selectedRows();
  if (rows.isEmpty()) {
    // A row that disappears takes its selection with it; keep the person until told otherwise.
    return;
  }
  const int id = rows.front().data(PeopleModel::TrackIdRole).toInt();
  if (id == selected_) return;
  selected_ = id;
  if (echo_) emit personSelected(id);
}

void PeopleView::selectPerson(int track_id) {
  selected_ = track_id;
  echo_ = false;
  reselect();
  echo_ = true;
}

void PeopleView::reselect() {
  const int row = model_->rowOf(selected_);
  if (row < 0) return;
  const QModelIndex at = proxy_->mapFromSource(model_->index(row, 0));
  if (table_->selectionModel()->isRowSelected(at.row(), {})) return;
  const bool old = echo_;
  echo_ = false;
  table_->selectionModel()->select(at,
                                   QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  echo_ = old;
}

}  // namespace heed::widgets
