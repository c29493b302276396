// PeopleModel follows the tracks by id (rows inserted, changed and removed in place), passes
// QAbstractItemModelTester, sorts numbers as numbers, and the view reports selections.
#include <QtTest>

#include <QAbstractItemModelTester>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QTableView>

#include "widgets/people_model.h"
#include "widgets/people_view.h"

using namespace heed::widgets;
using namespace heed::core;

namespace {
Track track(int id, double x, double y, double interest, double attention = -1) {
  Track t;
  t.id = id;
  t.state = interest >= 0 ? TrackState::Confirmed : TrackState::Tentative;
  t.base = {x, y};
  t.interest = interest;
  t.attention = attention;
  ColorModelOptions o;
  t.color.bins.assign(static_cast<size_t>(o.binCount()), 0.0f);
  t.color.bins[static_cast<size_t>(id % o.binCount())] = 1.0f;
  return t;
}
}  // namespace

class TestPeopleModel : public QObject {
  Q_OBJECT
 private slots:
  void updates_passTheModelTester() {
    PeopleModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setPeople({track(1, 1, 0, 0.5), track(2, 2, 1, -1)}, {});
    QCOMPARE(model.rowCount(), 2);
    model.setPeople({track(2, 2.1, 1, 0.3), track(3, 4, -1, 0.1)}, {});  // 1 gone, 3 new
    QCOMPARE(model.rowCount(), 2);
    QCOMPARE(model.trackId(0), 2);
    QCOMPARE(model.trackId(1), 3);
    model.setPeople({}, {});
    QCOMPARE(model.rowCount(), 0);
  }

  void cells_showTheValuesAnOperatorReads() {
    PeopleModel model;
    FaceCrop face;
    face.track_id = 1;
    face.bgr = cv::Mat(30, 24, CV_8UC3, cv::Scalar(20, 40, 200));
    model.setPeople({track(1, 1.0, 1.0, 0.72, 0.9), track(2, 3, 0, -1)}, {face});
    auto text = [&](int row, int col) { return model.index(row, col).data().toString(); };
    QCOMPARE(text(0, PeopleModel::Id), QStringLiteral("1"));
    QCOMPARE(text(0, PeopleModel::State), QStringLiteral("confirmed"));
    QCOMPARE(text(0, PeopleModel::Distance), QStringLiteral("1.41"));
    QCOMPARE(text(0, PeopleModel::Angle), QStringLiteral("45"));
    QCOMPARE(text(0, PeopleModel::Attention), QStringLiteral("0.90"));
    QCOMPARE(text(0, PeopleModel::Interest), QStringLiteral("0.72"));
    QCOMPARE(text(1, PeopleModel::Interest), QStringLiteral("—"));
    const QVariant swatch = model.index(0, PeopleModel::Clothes).data(Qt::DecorationRole);
    QVERIFY(swatch.canConvert<QImage>() && !swatch.value<QImage>().isNull());
    const QImage crop = model.index(0, PeopleModel::Face).data(Qt::DecorationRole).value<QImage>();
    QCOMPARE(crop.height(), 40);
    QCOMPARE(QColor(crop.pixel(5, 5)).red() > 150, true);  // BGR (20, 40, 200) is red
    QVERIFY(!model.index(1, PeopleModel::Face).data(Qt::DecorationRole).isValid());
    // The face stays when the next frame brings none.
    model.setPeople({track(1, 1.0, 1.0, 0.7, 0.9)}, {});
    QVERIFY(model.index(0, PeopleModel::Face).data(Qt::DecorationRole).isValid());
  }

  void proxy_sortsInterestAsNumbers() {
    PeopleModel model;
    PeopleView view(&model);
    model.setPeople(
        {track(1, 1, 0, 0.05), track(2, 1, 0, 0.9), track(3, 1, 0, 0.3), track(4, 1, 0, -1)}, {});
    QSortFilterProxyModel* proxy = view.proxy();
    view.table()->sortByColumn(PeopleModel::Interest, Qt::DescendingOrder);
    QCOMPARE(proxy->index(0, PeopleModel::Id).data().toString(), QStringLiteral("2"));
    QCOMPARE(proxy->index(1, PeopleModel::Id).data().toString(), QStringLiteral("3"));
    QCOMPARE(proxy->index(3, PeopleModel::Id).data().toString(),
             QStringLiteral("4"));  // not evaluated last
  }

  void view_selection_emitsPersonSelected_andFollowsOthers() {
    PeopleModel model;
    PeopleView view(&model);
    model.setPeople({track(1, 1, 0, 0.2), track(2, 1, 0, 0.8)}, {});
    QSignalSpy spy(&view, &PeopleView::personSelected);
    view.table()->selectRow(1);  // sorted by interest: row 1 is #1
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.takeFirst().at(0).toInt(), 1);
    view.selectPerson(2);  // from the camera: no echo
    QCOMPARE(spy.count(), 0);
    QCOMPARE(view.table()
                 ->selectionModel()
                 ->selectedRows()
                 .front()
                 .data(PeopleModel::TrackIdRole)
                 .toInt(),
             2);
    // A new frame that reorders the rows keeps #2 selected.
    model.setPeople({track(1, 1, 0, 0.95), track(2, 1, 0, 0.1)}, {});
    QCOMPARE(view.table()
                 ->selectionModel()
                 ->selectedRows()
                 .front()
                 .data(PeopleModel::TrackIdRole)
                 .toInt(),
             2);
    QCOMPARE(spy.count(), 0);
  }
};

QTEST_MAIN(TestPeopleModel)
#include "tst_people_model.moc"
