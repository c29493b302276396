// The link view shows the link state, round trip and latency, each stream's rate and drops,
// and says so when the robot speaks another protocol version.
#include <QtTest>

#include <QTableWidget>

#include "net/protocol.h"
#include "widgets/link_view.h"

using namespace heed::widgets;

class TestLinkView : public QObject {
  Q_OBJECT
 private slots:
  void showsStreams_andAVersionMismatch() {
    LinkView view;
    heed::net::LinkStatus link;
    link.up = true;
    link.rtt_ms = 1.25;
    view.setLinkStatus(link);
    QCOMPARE(view.stateText(), QStringLiteral("connected"));
    heed::net::Stats stats;
    stats.streams = {{"heed/maps", 15.0, 180000, 900, 3, 1, 2.0, 4.5},
                     {"heed/image", 30.0, 750000, 1800, 0, 0, 1.0, 2.0}};
    view.setStats(stats);
    QCOMPARE(view.streams()->rowCount(), 2);
    QCOMPARE(view.streams()->item(0, 0)->text(), QStringLiteral("heed/maps"));
    QCOMPARE(view.streams()->item(0, 4)->text(), QStringLiteral("3"));
    QCOMPARE(view.streams()->item(1, 2)->text(), QStringLiteral("750.0 kB/s"));
    view.setEndToEndLatency(7.5);
    QCOMPARE(view.latencyText(), QStringLiteral("7.5 ms"));
    view.setProtocolVersions(2, heed::net::kProtocolVersion);
    QVERIFY2(
        view.versionText().contains(QStringLiteral("Robot speaks protocol v2, this console v1")),
        qPrintable(view.versionText()));
    link.up = false;
    view.setLinkStatus(link);
    QCOMPARE(view.stateText(), QStringLiteral("down"));
  }

  void beforeAnyHeartbeat_saysSo() {
    LinkView view;
    QCOMPARE(view.stateText(), QStringLiteral("down"));
    QVERIFY(view.versionText().contains(QStringLiteral("Protocol v1")));
  }
};

QTEST_MAIN(TestLinkView)
#include "tst_link_view.moc"
