#pragma once
// The people table: a PeopleModel behind a sorting proxy (numbers sort as numbers). Selecting
// a row emits personSelected(track id); selectPerson() follows a selection made elsewhere
// (camera, map) without echoing it back. GUI thread only.
#include <QWidget>

class QSortFilterProxyModel;
class QTableView;

namespace heed::widgets {

class PeopleModel;

class PeopleView : public QWidget {
  Q_OBJECT
 public:
  explicit PeopleView(PeopleModel* model, QWidget* parent = nullptr);

  QTableView* table() const { return table_; }
  QSortFilterProxyModel* proxy() const { return proxy_; }
  int selectedPerson() const { return selected_; }

 public slots:
  void selectPerson(int track_id);

 signals:
  void personSelected(int track_id);

 private:
  void selectionChanged();
  void reselect();  // keeps the selected person selected after rows move

  PeopleModel* model_;
  QSortFilterProxyModel* proxy_;
  QTableView* table_;
  int selected_ = -1;
  bool echo_ = true;
};

}  // namespace heed::widgets
