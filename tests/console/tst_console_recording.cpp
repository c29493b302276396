// heed-console records what a real heed-robot (simulator, over tcp on 127.0.0.1) sends, then
// plays the file back on its timeline: the recording holds the payloads byte for byte under
// their topics; a seek shows the frame that was latest at that time (read independently from
// the file with the MCAP reader), steps go frame by frame, the events are timeline markers,
// playing to the end stops on the last frame, and going back to live shows the robot again.
// A file that is not a recording is refused with the reason and the console stays live.
#include <QtTest>

#include <QComboBox>
#include <QPushButton>

#include "../app/robot_process.h"
#include "app/console/console_bridge.h"
#include "app/console/main_window.h"
#include "net/codec/perception_codec.h"
#include "net/mcap/mcap_reader.h"
#include "net/protocol.h"
#include "widgets/camera_view.h"
#include "widgets/people_model.h"
#include "widgets/playback_bar.h"
#include "widgets/skills_panel.h"

using namespace heed;

namespace {

struct RecordedFrame {
  double t = 0;  // s from the recording's first message
  long frame = 0;
};

// The perception frames of a recording with their times, straight from the MCAP reader.
std::vector<RecordedFrame> recordedFrames(const std::string& path) {
  std::vector<RecordedFrame> out;
  auto r = net::McapReader::open(path);
  if (!r) return out;
  const std::uint64_t start = (*r)->startTime();
  (*r)->select({0, ~0ull, {net::topics::kPerception}});
  while (auto m = (*r)->next()) {
    auto p = net::decodePerception(m->data);
    if (p) out.push_back({(m->log_time - start) * 1e-9, p->frame});
  }
  return out;
}

long shownFrame(const app::console::MainWindow& w) {
  return w.lastPerception() ? w.lastPerception()->frame : -1;
}

}  // namespace

class TestConsoleRecording : public QObject {
  Q_OBJECT

  QProcess robot_;
  QTemporaryDir dir_;
  std::unique_ptr<app::console::ConsoleBridge> bridge_;
  std::unique_ptr<app::console::MainWindow> window_;
  QString path_;
  std::vector<RecordedFrame> frames_;

 private slots:
  void initTestCase() {
    const auto seen =
        test::startRobot(robot_, {"--sim", "interest", "--telemetry", "tcp://127.0.0.1:0",
                                  "--commands", "tcp://127.0.0.1:0"});
    QVERIFY2(!seen.commands.isEmpty(), seen.output.constData());
    bridge_ = std::make_unique<app::console::ConsoleBridge>(
        app::console::RobotEndpoints{seen.telemetry, seen.commands});
    window_ = std::make_unique<app::console::MainWindow>(*bridge_);
    window_->resize(1600, 1000);
    window_->show();
    QTRY_VERIFY_WITH_TIMEOUT(window_->people()->rowCount() > 0, 20000);
    path_ = dir_.filePath("session.mcap");
  }

  void cleanupTestCase() {
    window_.reset();
    bridge_.reset();
    robot_.kill();
    robot_.waitForFinished();
  }

  void recordWhatArrives_fileHoldsTheFramesAndEvents() {
    window_->startRecording(path_);
    QTRY_VERIFY_WITH_TIMEOUT(window_->recordingText().contains("REC"), 10000);
    const long first = shownFrame(*window_);
    // A skill change during the recording, to be found as a marker on the timeline.
    auto* look = window_->skills()->skillButton("LookForPerson");
    QVERIFY(look);
    QTRY_VERIFY_WITH_TIMEOUT(look->isEnabled(), 10000);  // once the command link is up
    look->click();
    QTRY_VERIFY_WITH_TIMEOUT(window_->eventsText().contains("SkillStarted"), 10000);
    // The robot publishes perception at its stream rate, not every frame: frame numbers have
    // gaps, so wait for more frame numbers than the frames the checks below need.
    QTRY_VERIFY_WITH_TIMEOUT(shownFrame(*window_) >= first + 60, 30000);
    window_->stopRecording();
    QTRY_VERIFY_WITH_TIMEOUT(window_->recordingText().startsWith("recorded"), 10000);
    QVERIFY2(window_->recordingText().contains("0 dropped"), qPrintable(window_->recordingText()));
    frames_ = recordedFrames(path_.toStdString());
    QVERIFY2(frames_.size() >= 20, qPrintable(QString::number(frames_.size())));
    for (size_t i = 1; i < frames_.size(); ++i) QVERIFY(frames_[i].frame > frames_[i - 1].frame);
  }

  void playback_seekStepPlayToTheEnd_showTheRecordedFrames() {
    QVERIFY(!frames_.empty());
    window_->openRecording(path_);
    QTRY_VERIFY_WITH_TIMEOUT(window_->inPlayback(), 10000);
    widgets::PlaybackBar* bar = window_->playbackBar();
    QVERIFY(bar->isVisible());
    QTRY_COMPARE_WITH_TIMEOUT(shownFrame(*window_), frames_.front().frame, 5000);
    bool skill_marker = false;
    for (const auto& m : bar->markers())
      skill_marker |= m.kind == widgets::PlaybackMarker::Kind::Skill;
    QVERIFY(skill_marker);

    // Seek between two frames: the earlier one is what was latest then.
    const size_t mid = frames_.size() / 2;
    const double between = 0.5 * (frames_[mid].t + frames_[mid + 1].t);
    emit bar->seekRequested(between);
    QTRY_COMPARE_WITH_TIMEOUT(shownFrame(*window_), frames_[mid].frame, 5000);
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(bar->position() - between) < 1e-3, 5000);
    QVERIFY(!window_->camera()->image().isNull());  // never blank after a seek
    QVERIFY(window_->people()->rowCount() > 0);

    emit bar->stepRequested(+1);
    QTRY_COMPARE_WITH_TIMEOUT(shownFrame(*window_), frames_[mid + 1].frame, 5000);
    emit bar->stepRequested(-1);
    QTRY_COMPARE_WITH_TIMEOUT(shownFrame(*window_), frames_[mid].frame, 5000);
    // The live robot keeps sending (≥ 10 frames/s) but the recording owns the views.
    QTest::qWait(300);
    QCOMPARE(shownFrame(*window_), frames_[mid].frame);

    // Play at 4×: it runs to the end, stops there on the last frame.
    bar->speedBox()->setCurrentIndex(bar->speedBox()->findText("4×"));
    emit bar->playToggled(true);
    QTRY_VERIFY_WITH_TIMEOUT(bar->playing(), 5000);
    QTRY_COMPARE_WITH_TIMEOUT(shownFrame(*window_), frames_.back().frame, 30000);
    QTRY_VERIFY_WITH_TIMEOUT(!bar->playing(), 10000);

    window_->backToLive();
    QVERIFY(!window_->inPlayback());
    QTRY_VERIFY_WITH_TIMEOUT(shownFrame(*window_) > frames_.back().frame, 10000);
  }

  void notARecording_refusedWithTheReason_consoleStaysLive() {
    const QString bad = dir_.filePath("notes.mcap");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("these are someone's notes, not a recording\n");
    f.close();
    window_->openRecording(bad);
    QTRY_VERIFY_WITH_TIMEOUT(window_->eventsText().contains("Cannot play " + bad), 10000);
    QVERIFY(!window_->inPlayback());
    const long live = shownFrame(*window_);
    QTRY_VERIFY_WITH_TIMEOUT(shownFrame(*window_) > live, 10000);  // still live
  }

  void cutRecording_playsWhatIsReadable_andSaysItWasCut() {
    QFile whole(path_);
    QVERIFY(whole.open(QIODevice::ReadOnly));
    const QByteArray bytes = whole.readAll();
    const QString cut = dir_.filePath("cut.mcap");
    QFile f(cut);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(bytes.left(bytes.size() * 2 / 3));  // as if the console died while recording
    f.close();
    window_->openRecording(cut);
    QTRY_VERIFY_WITH_TIMEOUT(window_->inPlayback(), 10000);
    QTRY_VERIFY_WITH_TIMEOUT(window_->eventsText().contains("cut.mcap: "), 5000);
    const auto readable = recordedFrames(cut.toStdString());
    QVERIFY(readable.size() >= 2 && readable.size() < frames_.size());
    emit window_->playbackBar()->seekRequested(readable[0].t);
    QTRY_COMPARE_WITH_TIMEOUT(shownFrame(*window_), readable[0].frame, 5000);
    emit window_->playbackBar()->stepRequested(+1);
    QTRY_COMPARE_WITH_TIMEOUT(shownFrame(*window_), readable[1].frame, 5000);
    window_->backToLive();
  }
};

QTEST_MAIN(TestConsoleRecording)
#include "tst_console_recording.moc"
