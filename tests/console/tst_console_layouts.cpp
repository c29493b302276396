// The named layouts of the console fit a 1920×1080 screen and show what they promise, so an
// operator's first look is not a window cut off at the edges.
#include <QtTest>

#include <QDockWidget>
#include <QSettings>
#include <QTemporaryDir>

#include "app/console/console_bridge.h"
#include "app/console/main_window.h"

using namespace heed;

class TestConsoleLayouts : public QObject {
  Q_OBJECT

 private slots:
  void layout_fitsFullHd_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QStringList>("shown");
    QTest::newRow("Operator") << "Operator" << QStringList{"Robot",  "Skills", "Plan-view maps",
                                                           "People", "Link",   "Events"};
    QTest::newRow("Tuning") << "Tuning"
                            << QStringList{"Skills", "Fuzzy inspector", "Membership editor",
                                           "People", "Events"};
    QTest::newRow("Demo") << "Demo"
                          << QStringList{"Skills", "Plan-view maps", "People", "Fuzzy inspector"};
  }

  void layout_fitsFullHd() {
    QFETCH(QString, name);
    QFETCH(QStringList, shown);
    app::console::RobotEndpoints ep;
    ep.telemetry = "tcp://127.0.0.1:1";
    ep.commands = "tcp://127.0.0.1:2";
    app::console::ConsoleBridge bridge(ep);
    app::console::MainWindow w(bridge);
    w.applyLayout(name);
    w.resize(1920, 1080);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const QSize min = w.minimumSizeHint();
    QVERIFY2(min.width() <= 1920 && min.height() <= 1080,
             qPrintable(
                 QString("%1 needs at least %2x%3").arg(name).arg(min.width()).arg(min.height())));
    QVERIFY2(w.width() <= 1920 && w.height() <= 1080,
             qPrintable(QString("%1 came out %2x%3").arg(name).arg(w.width()).arg(w.height())));
    for (QDockWidget* d : w.findChildren<QDockWidget*>())
      QCOMPARE(d->isVisible(), shown.contains(d->windowTitle()));
  }

  // The layout an operator leaves is the one the next console opens with (saved on close,
  // restored at start unless --layout is given).
  void closedWindow_itsLayoutIsRestoredByTheNext() {
    QTemporaryDir home;
    QVERIFY(home.isValid());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, home.path());
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, home.path());
    app::console::RobotEndpoints ep;
    ep.telemetry = "tcp://127.0.0.1:1";
    ep.commands = "tcp://127.0.0.1:2";
    const QStringList tuning{"Skills", "Fuzzy inspector", "Membership editor", "People", "Events"};
    {
      app::console::ConsoleBridge bridge(ep);
      app::console::MainWindow w(bridge);
      QVERIFY(!w.restoreSavedLayout());  // nothing saved yet
      w.applyLayout("Tuning");
      w.resize(1920, 1080);
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      QVERIFY(w.close());
    }
    app::console::ConsoleBridge bridge(ep);
    app::console::MainWindow next(bridge);  // opens in Operator
    QVERIFY(next.restoreSavedLayout());
    next.resize(1920, 1080);
    next.show();
    QVERIFY(QTest::qWaitForWindowExposed(&next));
    for (QDockWidget* d : next.findChildren<QDockWidget*>())
      QVERIFY2(d->isVisible() == tuning.contains(d->windowTitle()), qPrintable(d->windowTitle()));
  }
};

QTEST_MAIN(TestConsoleLayouts)
#include "tst_console_layouts.moc"
