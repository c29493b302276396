// The playback bar: the position reads relative to the recording's start, the track seeks
// where it is pressed and dragged (clamped, never fought by the player), the buttons and keys
// ask the player, the play button follows the player's answer, the events are drawn as
// coloured ticks with their tooltips, and everything is disabled without a recording.
#include <cmath>
#include <limits>

#include <QtTest>

#include <QAbstractButton>
#include <QComboBox>
#include <QShortcut>
#include <QSignalSpy>
#include <QToolTip>

#include "widgets/playback_bar.h"

using namespace heed::widgets;

namespace {
bool greenish(QRgb c) { return qGreen(c) > qRed(c) + 50 && qGreen(c) > qBlue(c) + 50; }

// Whether any pixel in the track's column x is greenish.
bool columnHasGreen(const QImage& image, const QWidget* track, int x) {
  const double scale = static_cast<double>(image.width()) / track->width();
  const int ix = static_cast<int>(std::lround(x * scale));
  for (int y = 0; y < image.height(); ++y)
    if (greenish(image.pixel(ix, y))) return true;
  return false;
}

PlaybackMarker marker(double t, PlaybackMarker::Kind kind, const QString& label) {
  PlaybackMarker m;
  m.time = t;
  m.kind = kind;
  m.label = label;
  return m;
}
}  // namespace

class TestPlaybackBar : public QObject {
  Q_OBJECT
 private:
  // A shown bar with the recording 10 s … 70 s, so the track has its laid-out width.
  static void showRecording(PlaybackBar& bar) {
    bar.resize(900, 40);
    bar.setRange(10, 70);
    bar.show();
    QVERIFY(QTest::qWaitForWindowExposed(&bar));
  }
  static QPoint at(const PlaybackBar& bar, double t) {
    return {bar.xForTime(t), bar.track()->height() / 2};
  }
  // One pixel's worth of recording time.
  static double pixelTime(const PlaybackBar& bar) {
    return bar.timeForX(101) - bar.timeForX(100) + 1e-9;
  }

 private slots:
  void position_readsRelativeToTheStart_andPixelsRoundTrip() {
    PlaybackBar bar;
    showRecording(bar);
    bar.setPosition(40);
    QCOMPARE(bar.position(), 40.0);
    QCOMPARE(bar.timeText(), QStringLiteral("30.0 s / 60.0 s"));
    for (double t : {10.0, 25.0, 40.0, 63.7, 70.0})
      QVERIFY2(std::abs(bar.timeForX(bar.xForTime(t)) - t) <= pixelTime(bar),
               qPrintable(QString::number(t)));
    for (int x : {bar.xForTime(10), 100, 400, bar.xForTime(70)})
      QVERIFY2(std::abs(bar.xForTime(bar.timeForX(x)) - x) <= 1, qPrintable(QString::number(x)));
    QVERIFY(bar.xForTime(10) < bar.xForTime(40));
    QVERIFY(bar.xForTime(40) < bar.xForTime(70));
  }

  void setPosition_isClampedToTheRange_andEmitsNothing() {
    PlaybackBar bar;
    showRecording(bar);
    QSignalSpy seeks(&bar, &PlaybackBar::seekRequested);
    bar.setPosition(100);
    QCOMPARE(bar.position(), 70.0);
    QCOMPARE(bar.timeText(), QStringLiteral("60.0 s / 60.0 s"));
    bar.setPosition(std::numeric_limits<double>::quiet_NaN());
    QCOMPARE(bar.position(), 70.0);
    bar.setPlaying(true);
    QCOMPARE(seeks.count(), 0);
  }

  void pressAndDrag_onTheTrack_seek() {
    PlaybackBar bar;
    showRecording(bar);
    QSignalSpy seeks(&bar, &PlaybackBar::seekRequested);
    QTest::mousePress(bar.track(), Qt::LeftButton, {}, at(bar, 25));
    QCOMPARE(seeks.count(), 1);
    QVERIFY(std::abs(seeks.last().at(0).toDouble() - 25) <= pixelTime(bar));
    QVERIFY(std::abs(bar.position() - 25) <= pixelTime(bar));  // the playhead moved now
    QTest::mouseMove(bar.track(), at(bar, 55));
    QCOMPARE(seeks.count(), 2);
    QVERIFY(std::abs(seeks.last().at(0).toDouble() - 55) <= pixelTime(bar));
    QTest::mouseRelease(bar.track(), Qt::LeftButton, {}, at(bar, 55));
    QCOMPARE(seeks.count(), 2);
  }

  void pressOutsideTheGroove_clampsToTheRange() {
    PlaybackBar bar;
    showRecording(bar);
    QSignalSpy seeks(&bar, &PlaybackBar::seekRequested);
    QTest::mouseClick(bar.track(), Qt::LeftButton, {}, QPoint(0, bar.track()->height() / 2));
    QCOMPARE(seeks.takeFirst().at(0).toDouble(), 10.0);
    QTest::mouseClick(bar.track(), Qt::LeftButton, {},
                      QPoint(bar.track()->width() - 1, bar.track()->height() / 2));
    QCOMPARE(seeks.takeFirst().at(0).toDouble(), 70.0);
  }

  void playerPositions_whileDragging_doNotFightTheDrag() {
    PlaybackBar bar;
    showRecording(bar);
    QTest::mousePress(bar.track(), Qt::LeftButton, {}, at(bar, 30));
    const double dragged = bar.position();
    bar.setPosition(50);  // the player still playing on
    QCOMPARE(bar.position(), dragged);
    QTest::mouseRelease(bar.track(), Qt::LeftButton, {}, at(bar, 30));
    bar.setPosition(50);
    QCOMPARE(bar.position(), 50.0);
  }

  // Hidden mid-drag (a dock closed, the window minimised): no release will come, so the drag
  // ends and the player moves the playhead again once the bar is back.
  void hiddenWhileDragging_endsTheDrag() {
    PlaybackBar bar;
    showRecording(bar);
    QTest::mousePress(bar.track(), Qt::LeftButton, {}, at(bar, 30));
    bar.hide();
    bar.show();
    QVERIFY(QTest::qWaitForWindowExposed(&bar));
    bar.setPosition(50);
    QCOMPARE(bar.position(), 50.0);
  }

  void buttons_askForFrameSteps_andPlay() {
    PlaybackBar bar;
    showRecording(bar);
    QSignalSpy steps(&bar, &PlaybackBar::stepRequested);
    QSignalSpy plays(&bar, &PlaybackBar::playToggled);
    QTest::mouseClick(bar.previousButton(), Qt::LeftButton);
    QTest::mouseClick(bar.nextButton(), Qt::LeftButton);
    QCOMPARE(steps.count(), 2);
    QCOMPARE(steps.at(0).at(0).toInt(), -1);
    QCOMPARE(steps.at(1).at(0).toInt(), +1);
    QVERIFY(bar.previousButton()->toolTip().contains(QStringLiteral("Left")));
    QVERIFY(bar.nextButton()->toolTip().contains(QStringLiteral("Right")));

    QCOMPARE(bar.playButton()->toolTip(), QStringLiteral("Play (Space)"));
    QTest::mouseClick(bar.playButton(), Qt::LeftButton);
    QCOMPARE(plays.count(), 1);
    QCOMPARE(plays.takeFirst().at(0).toBool(), true);
    QCOMPARE(bar.playButton()->toolTip(), QStringLiteral("Play (Space)"));  // not until the player
    QVERIFY(!bar.playing());
    bar.setPlaying(true);
    QCOMPARE(bar.playButton()->toolTip(), QStringLiteral("Pause (Space)"));
    QTest::mouseClick(bar.playButton(), Qt::LeftButton);
    QCOMPARE(plays.takeFirst().at(0).toBool(), false);
  }

  void keys_withFocus_playStepAndJumpToTheEnds() {
    PlaybackBar bar;
    showRecording(bar);
    bar.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&bar));
    bar.setFocus();
    QVERIFY(bar.hasFocus());
    QSignalSpy plays(&bar, &PlaybackBar::playToggled);
    QSignalSpy steps(&bar, &PlaybackBar::stepRequested);
    QSignalSpy seeks(&bar, &PlaybackBar::seekRequested);
    QTest::keyClick(&bar, Qt::Key_Space);
    QCOMPARE(plays.count(), 1);
    QCOMPARE(plays.takeFirst().at(0).toBool(), true);
    QTest::keyClick(&bar, Qt::Key_Left);
    QTest::keyClick(&bar, Qt::Key_Right);
    QCOMPARE(steps.count(), 2);
    QCOMPARE(steps.at(0).at(0).toInt(), -1);
    QCOMPARE(steps.at(1).at(0).toInt(), +1);
    QTest::keyClick(&bar, Qt::Key_End);
    QCOMPARE(seeks.takeFirst().at(0).toDouble(), 70.0);
    QCOMPARE(bar.position(), 70.0);
    QTest::keyClick(&bar, Qt::Key_Home);
    QCOMPARE(seeks.takeFirst().at(0).toDouble(), 10.0);
  }

  // The console's emergency stop is Space on the whole window: it must win over play/pause.
  void space_yieldsToAWindowShortcut() {
    QWidget window;
    auto* bar = new PlaybackBar(&window);
    bar->setRange(0, 60);
    auto* stop = new QShortcut(QKeySequence(Qt::Key_Space), &window);
    stop->setContext(Qt::WindowShortcut);
    QSignalSpy stops(stop, &QShortcut::activated);
    QSignalSpy plays(bar, &PlaybackBar::playToggled);
    window.show();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    bar->setFocus();
    QTest::keyClick(bar, Qt::Key_Space);
    QCOMPARE(stops.count(), 1);
    QCOMPARE(plays.count(), 0);
  }

  void markers_areDrawnAsColouredTicks() {
    PlaybackBar bar;
    showRecording(bar);
    bar.setMarkers(
        {marker(40, PlaybackMarker::Kind::PersonFound, QStringLiteral("person 3 found"))});
    QCOMPARE(bar.markers().size(), std::size_t{1});
    const QImage image = bar.track()->grab().toImage();
    QVERIFY(columnHasGreen(image, bar.track(), bar.xForTime(40)));
    QVERIFY(!columnHasGreen(image, bar.track(), bar.xForTime(60)));
    QVERIFY(!columnHasGreen(image, bar.track(), bar.xForTime(20)));
  }

  void markers_outsideTheRange_areNotDrawn() {
    PlaybackBar bar;
    showRecording(bar);
    bar.setMarkers({marker(90, PlaybackMarker::Kind::PersonFound, QStringLiteral("later"))});
    const QImage image = bar.track()->grab().toImage();
    QVERIFY(!columnHasGreen(image, bar.track(), bar.xForTime(70)));
    QVERIFY(bar.markerToolTip(bar.xForTime(70)).isEmpty());
  }

  void markers_areKeptInTimeOrder() {
    PlaybackBar bar;
    bar.setMarkers({marker(50, PlaybackMarker::Kind::Skill, QStringLiteral("b")),
                    marker(20, PlaybackMarker::Kind::PersonLost, QStringLiteral("a"))});
    QCOMPARE(bar.markers().front().label, QStringLiteral("a"));
    QCOMPARE(bar.markers().back().label, QStringLiteral("b"));
  }

  void hoverNearAMarker_showsItsLabelAndTime() {
    PlaybackBar bar;
    showRecording(bar);
    bar.setMarkers({marker(40, PlaybackMarker::Kind::PersonFound, QStringLiteral("person 3 found")),
                    marker(41, PlaybackMarker::Kind::Skill, {})});
    const QString tip = bar.markerToolTip(bar.xForTime(40) + 2);
    QVERIFY2(tip.contains(QStringLiteral("30.0 s — person 3 found")), qPrintable(tip));
    QVERIFY(bar.markerToolTip(bar.xForTime(41)).contains(QStringLiteral("31.0 s — skill")));
    QVERIFY(bar.markerToolTip(bar.xForTime(60)).isEmpty());

    QHelpEvent help(QEvent::ToolTip, at(bar, 40), bar.track()->mapToGlobal(at(bar, 40)));
    QCoreApplication::sendEvent(bar.track(), &help);
    QVERIFY2(QToolTip::text().contains(QStringLiteral("person 3 found")),
             qPrintable(QToolTip::text()));
    QToolTip::hideText();
  }

  void noRange_disablesEverything_andSaysSo() {
    PlaybackBar bar;
    QCOMPARE(bar.timeText(), QStringLiteral("no recording"));
    QVERIFY(!bar.hasRange());
    for (QWidget* w :
         std::initializer_list<QWidget*>{bar.playButton(), bar.previousButton(), bar.nextButton(),
                                         bar.track(), bar.speedBox(), bar.loopBox()})
      QVERIFY(!w->isEnabled());
    bar.setRange(10, 70);
    QVERIFY(bar.playButton()->isEnabled());
    QVERIFY(bar.track()->isEnabled());
    bar.setRange(5, 5);
    QCOMPARE(bar.timeText(), QStringLiteral("no recording"));
    QVERIFY(!bar.track()->isEnabled());
    QVERIFY(!bar.speedBox()->isEnabled());

    QSignalSpy plays(&bar, &PlaybackBar::playToggled);
    QTest::keyClick(&bar, Qt::Key_Space);
    QCOMPARE(plays.count(), 0);
  }

  void speedAndLoop_emitTheirChanges() {
    PlaybackBar bar;
    showRecording(bar);
    QCOMPARE(bar.speed(), 1.0);
    QVERIFY(!bar.loop());
    QCOMPARE(bar.speedBox()->count(), 5);
    QCOMPARE(bar.speedBox()->currentText(), QStringLiteral("1×"));
    QSignalSpy speeds(&bar, &PlaybackBar::speedChanged);
    QSignalSpy loops(&bar, &PlaybackBar::loopToggled);
    bar.speedBox()->setCurrentIndex(bar.speedBox()->findText(QStringLiteral("2×")));
    QCOMPARE(speeds.count(), 1);
    QCOMPARE(speeds.takeFirst().at(0).toDouble(), 2.0);
    QCOMPARE(bar.speed(), 2.0);
    QTest::mouseClick(bar.loopBox(), Qt::LeftButton);
    QCOMPARE(loops.count(), 1);
    QCOMPARE(loops.takeFirst().at(0).toBool(), true);
    QVERIFY(bar.loop());
  }

  void source_keepsTheFullName() {
    PlaybackBar bar;
    bar.setSource(QStringLiteral("session_2024-05-01_12-00-00.mcap"));
    QCOMPARE(bar.sourceText(), QStringLiteral("session_2024-05-01_12-00-00.mcap"));
  }
};

QTEST_MAIN(TestPlaybackBar)
#include "tst_playback_bar.moc"
