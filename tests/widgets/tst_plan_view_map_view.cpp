// The plan view draws each cell where its metric position is, in the colormap's colours,
// with a colour bar in the map's unit; hover reads the cell; zoom and pan are shared.
#include <QtTest>

#include <QCheckBox>
#include <QSignalSpy>

#include "widgets/color_bar.h"
#include "widgets/map_panel.h"
#include "widgets/plan_view_canvas.h"
#include "widgets/plan_view_map_view.h"
#include "widgets/track_palette.h"

using namespace heed::widgets;
using heed::core::PlanViewMaps;

namespace {

// A 6 × 6 m map, 0.1 m cells, all zero but one hot likelihood cell at (x, y) = (2.05, 0.95).
PlanViewMaps oneHotCell(double yaw = 0) {
  PlanViewMaps m;
  m.grid.cell = 0.1;
  m.grid.x_min = 0, m.grid.x_max = 6, m.grid.y_min = -3, m.grid.y_max = 3;
  m.grid.yaw = yaw;
  const int rows = m.grid.rows(), cols = m.grid.cols();
  m.occupancy = cv::Mat(rows, cols, CV_32FC1, cv::Scalar(0));
  m.height = cv::Mat(rows, cols, CV_32FC1, cv::Scalar(0.5));
  m.likelihood = cv::Mat(rows, cols, CV_32FC1, cv::Scalar(0));
  // Map frame x = x_min + (row + 0.5)·δ, y = y_max − (col + 0.5)·δ.
  m.likelihood.at<float>(20, 20) = 1.0f;
  m.occupancy.at<float>(20, 20) = 0.004f;
  m.height.at<float>(20, 20) = 1.8f;
  return m;
}

struct Fixture {
  PlanViewMapView view;
  Fixture() {
    PlanViewLayers none;
    none.grid = none.fov = none.robot = none.candidates = none.tracks = false;
    view.setLayers(none);
    view.resize(700, 640);
    view.show();
  }
  PlanViewCanvas* canvas(MapKind k) { return view.panel(k)->canvas(); }
};

}  // namespace

class TestPlanViewMapView : public QObject {
  Q_OBJECT
 private slots:
  void hotCell_isDrawnInTheTopColourAtItsMetricPosition_data() {
    QTest::addColumn<double>("yaw");
    QTest::newRow("map frame = base_link") << 0.0;
    QTest::newRow("map turned 30 deg with the PTU") << 0.5235987755982988;
  }
  void hotCell_isDrawnInTheTopColourAtItsMetricPosition() {
    QFETCH(double, yaw);
    Fixture f;
    f.view.setMaps(oneHotCell(yaw));
    QVERIFY(QTest::qWaitForWindowExposed(&f.view));
    PlanViewCanvas* c = f.canvas(MapKind::Likelihood);
    f.view.setDisplay(MapDisplay::Likelihood);
    c->setView(100, {3, 0});  // 10 px per cell
    const QImage img = c->grab().toImage();
    const Eigen::Vector2d hot = oneHotCell(yaw).grid.cellCentre(20, 20);
    const QPoint at = c->toScreen(hot).toPoint();
    const Colormap viridis(ColormapKind::Viridis);
    QCOMPARE(QColor(img.pixel(at)), QColor(viridis.highest()));
    // Half a cell beside it (in map-frame x) is already a cold cell.
    const Eigen::Vector2d cold = oneHotCell(yaw).grid.cellCentre(21.2, 20);
    QCOMPARE(QColor(img.pixel(c->toScreen(cold).toPoint())), QColor(viridis.lowest()));
  }

  void colourBar_showsTheUnitAndTheColormapEnds() {
    Fixture f;
    f.view.setMaps(oneHotCell());
    f.view.setDisplay(MapDisplay::SideBySide);
    QVERIFY(QTest::qWaitForWindowExposed(&f.view));
    ColorBar* bar = f.view.panel(MapKind::Likelihood)->colorBar();
    QVERIFY(bar->isVisible());
    QCOMPARE(bar->label(), QStringLiteral("likelihood (unitless)"));
    QCOMPARE(f.view.panel(MapKind::Height)->colorBar()->label(), QStringLiteral("height (m)"));
    QCOMPARE(f.view.panel(MapKind::Occupancy)->colorBar()->label(),
             QStringLiteral("occupancy (m²)"));
    const QImage img = bar->grab().toImage();
    const QRect g = bar->gradientRect();
    QCOMPARE(QColor(img.pixel(g.center().x(), g.top() + 1)).name(),
             QColor(bar->colormap().highest()).name());
    QCOMPARE(QColor(img.pixel(g.center().x(), g.bottom() - 1)).name(),
             QColor(bar->colormap().lowest()).name());
  }

  void occupancyAutoRange_spansZeroToTheMaximum() {
    Fixture f;
    f.view.setMaps(oneHotCell());
    ColorBar* bar = f.view.panel(MapKind::Occupancy)->colorBar();
    QCOMPARE(bar->lo(), 0.0);
    QCOMPARE(bar->hi(), double(0.004f));
    MapStyle s = f.view.panel(MapKind::Occupancy)->style();
    s.normalised = true;  // ÷ cell area 0.01 m²
    f.view.panel(MapKind::Occupancy)->setStyle(s);
    QVERIFY(std::abs(bar->hi() - 0.4) < 1e-6);
    QVERIFY(bar->label().contains(QStringLiteral("cell area")));
  }

  void fixedRange_isKeptWhateverTheValues() {
    Fixture f;
    f.view.setMaps(oneHotCell());
    ColorBar* bar = f.view.panel(MapKind::Height)->colorBar();
    QCOMPARE(bar->lo(), 0.5);
    QCOMPARE(bar->hi(), 2.3);
  }

  void hover_readsTheCellValueAndMetres() {
    Fixture f;
    f.view.setMaps(oneHotCell());
    f.view.setDisplay(MapDisplay::Height);
    QVERIFY(QTest::qWaitForWindowExposed(&f.view));
    PlanViewCanvas* c = f.canvas(MapKind::Height);
    const QPointF at = c->toScreen(oneHotCell().grid.cellCentre(20, 20));
    QTest::mouseMove(c, at.toPoint());
    QVERIFY2(c->hoverText().contains(QStringLiteral("height 1.8 m")), qPrintable(c->hoverText()));
    QVERIFY2(c->hoverText().contains(QStringLiteral("x 2.0")), qPrintable(c->hoverText()));
    QVERIFY2(c->hoverText().contains(QStringLiteral("y 0.9")), qPrintable(c->hoverText()));
    // The next frame changes the cell under the still cursor: the read-out follows.
    PlanViewMaps next = oneHotCell();
    next.height.at<float>(20, 20) = 1.6f;
    f.view.setMaps(next);
    QVERIFY2(c->hoverText().contains(QStringLiteral("height 1.6 m")), qPrintable(c->hoverText()));
  }

  void wheel_zoomsAboutTheCursorInEveryPanel() {
    Fixture f;
    f.view.setMaps(oneHotCell());
    f.view.setDisplay(MapDisplay::SideBySide);
    QVERIFY(QTest::qWaitForWindowExposed(&f.view));
    PlanViewCanvas* c = f.canvas(MapKind::Likelihood);
    const QPointF at(c->width() * 0.3, c->height() * 0.4);
    const Eigen::Vector2d under = c->toBase(at);
    const double before = c->pixelsPerMetre();
    QWheelEvent wheel(at, c->mapToGlobal(at), {}, QPoint(0, 240), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(c, &wheel);
    QVERIFY(c->pixelsPerMetre() > before * 1.2);
    QVERIFY((c->toBase(at) - under).norm() < 1e-9);
    QCOMPARE(f.canvas(MapKind::Height)->pixelsPerMetre(), c->pixelsPerMetre());
  }

  void drag_pansByTheDraggedDistance() {
    Fixture f;
    f.view.setMaps(oneHotCell());
    f.view.setDisplay(MapDisplay::Likelihood);
    QVERIFY(QTest::qWaitForWindowExposed(&f.view));
    PlanViewCanvas* c = f.canvas(MapKind::Likelihood);
    c->setView(50, {3, 0});
    QTest::mousePress(c, Qt::LeftButton, {}, QPoint(100, 100));
    QTest::mouseMove(c, QPoint(150, 100));
    QTest::mouseRelease(c, Qt::LeftButton, {}, QPoint(150, 100));
    // 50 px to the right = 1 m: the view's centre moved 1 m to the robot's left (+y).
    QVERIFY(std::abs(c->centre().y() - 1.0) < 1e-9);
    QVERIFY(std::abs(c->centre().x() - 3.0) < 1e-9);
  }

  void track_isDrawnInItsColourWithItsEllipse() {
    Fixture f;
    PlanViewLayers tracks;
    tracks.grid = tracks.fov = tracks.robot = tracks.candidates = false;
    f.view.setLayers(tracks);
    f.view.setMaps(oneHotCell());
    heed::core::Track t;
    t.id = 4;
    t.state = heed::core::TrackState::Confirmed;
    t.x << 3.0, -1.0, 0, 0;
    t.base = {3.0, -1.0};
    t.P = Eigen::Matrix4d::Identity() * 0.04;  // σ = 0.2 m: the 2σ ellipse has radius 0.4 m
    f.view.setTracks({t});
    QVERIFY(QTest::qWaitForWindowExposed(&f.view));
    PlanViewCanvas* c = f.canvas(MapKind::Likelihood);
    c->setView(100, {3, 0});
    const QImage img = c->grab().toImage();
    QCOMPARE(QColor(img.pixel(c->toScreen(t.base).toPoint())).name(), trackColor(4).name());
    // On the ellipse's outline 0.4 m ahead, the track colour dominates the dark background.
    const QColor rim(img.pixel(c->toScreen(t.base + Eigen::Vector2d(0.4, 0)).toPoint()));
    QVERIFY2(rim != QColor(Colormap().lowest()), qPrintable(rim.name()));
    QCOMPARE(f.view.scene().trails.count(4), size_t(1));
  }

  void click_onATrack_selectsIt() {
    Fixture f;
    f.view.setMaps(oneHotCell());
    heed::core::Track t;
    t.id = 8;
    t.base = {2.0, 0.5};
    f.view.setTracks({t});
    QVERIFY(QTest::qWaitForWindowExposed(&f.view));
    PlanViewCanvas* c = f.canvas(MapKind::Likelihood);
    QSignalSpy spy(&f.view, &PlanViewMapView::personSelected);
    const QPoint at = c->toScreen(t.base).toPoint() + QPoint(3, 2);
    QTest::mouseClick(c, Qt::LeftButton, {}, at);
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.takeFirst().at(0).toInt(), 8);
    QCOMPARE(f.view.scene().selected_track, 8);
    QTest::mouseClick(c, Qt::LeftButton, {}, at + QPoint(60, 0));  // empty floor
    QCOMPARE(spy.count(), 0);
  }

  void trails_growWithMovementAndForgetDroppedTracks() {
    PlanViewMapView view;
    heed::core::Track t;
    t.id = 1;
    for (int i = 0; i < 5; ++i) {
      t.x << 1.0 + 0.1 * i, 0, 0, 0;
      view.setTracks({t});
    }
    QCOMPARE(view.scene().trails.at(1).size(), size_t(5));
    view.setTracks({t});  // did not move: no new point
    QCOMPARE(view.scene().trails.at(1).size(), size_t(5));
    view.setTracks({});
    QCOMPARE(view.scene().trails.count(1), size_t(0));
  }
};

QTEST_MAIN(TestPlanViewMapView)
#include "tst_plan_view_map_view.moc"
