// MainWindow: recording what arrives from the robot to MCAP, and playing a recording back on
// the timeline above the camera. While a recording plays, live snapshots are not shown (the
// link, commands and the E-stop stay live) and a banner names the file.
#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QStatusBar>

#include "app/console/main_window.h"
#include "widgets/playback_bar.h"

namespace heed::app::console {

namespace {
QString megabytes(std::uint64_t bytes) { return QString::number(bytes / 1048576.0, 'f', 1); }
}  // namespace

MainWindow::~MainWindow() {
  player_thread_.quit();
  player_thread_.wait();  // the player is deleted on its thread as it finishes
}

void MainWindow::buildPlayback() {
  qRegisterMetaType<PlaybackInfo>();
  qRegisterMetaType<ConsoleSnapshot>();
  playback_bar_ = new widgets::PlaybackBar(this);
  playback_bar_->hide();
  player_ = new ConsolePlayer;
  player_->moveToThread(&player_thread_);
  connect(&player_thread_, &QThread::finished, player_, &QObject::deleteLater);
  connect(player_, &ConsolePlayer::opened, this, &MainWindow::onPlaybackOpened);
  connect(player_, &ConsolePlayer::failed, this, &MainWindow::onPlaybackFailed);
  connect(player_, &ConsolePlayer::snapshot, this, [this](const ConsoleSnapshot& s) {
    if (playing_back_) onSnapshot(s);
  });
  connect(player_, &ConsolePlayer::position, this, [this](double t, bool playing) {
    playback_bar_->setPosition(t);
    playback_bar_->setPlaying(playing);
  });
  // The bar's requests, queued to the player's thread.
  auto* p = player_;
  connect(playback_bar_, &widgets::PlaybackBar::playToggled, p, &ConsolePlayer::play);
  connect(playback_bar_, &widgets::PlaybackBar::seekRequested, p, &ConsolePlayer::seek);
  connect(playback_bar_, &widgets::PlaybackBar::stepRequested, p, &ConsolePlayer::step);
  connect(playback_bar_, &widgets::PlaybackBar::speedChanged, p, &ConsolePlayer::setSpeed);
  connect(playback_bar_, &widgets::PlaybackBar::loopToggled, p, &ConsolePlayer::setLoop);
  player_thread_.start();
  recording_label_ = new QLabel(this);
  statusBar()->addWidget(recording_label_);
}

void MainWindow::buildRecordingMenu() {
  QMenu* m = menuBar()->addMenu(tr("&Recording"));
  m->addAction(tr("Record what arrives…"), QKeySequence(tr("Ctrl+R")), this, [this] {
    const QString name = QStringLiteral("heed-console-%1.mcap")
                             .arg(QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss"));
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Record to"), QDir::home().filePath(name), tr("MCAP recordings (*.mcap)"));
    if (!path.isEmpty()) startRecording(path);
  });
  m->addAction(tr("Stop recording"), this, &MainWindow::stopRecording);
  m->addSeparator();
  m->addAction(tr("Open recording…"), QKeySequence::Open, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Play a recording"), QDir::homePath(),
                                     tr("MCAP recordings (*.mcap);;All files (*)"));
    if (!path.isEmpty()) openRecording(path);
  });
  m->addAction(tr("Back to live"), this, &MainWindow::backToLive);
}

void MainWindow::startRecording(const QString& path) { bridge_.startRecording(path); }
void MainWindow::stopRecording() { bridge_.stopRecording(); }
QString MainWindow::recordingText() const { return recording_label_->text(); }

void MainWindow::onRecording(const RecordingStatus& s) {
  const QString file = QFileInfo(s.path).fileName();
  if (!s.error.isEmpty()) {
    recording_label_->setText(tr("recording %1: %2").arg(file, s.error));
    logEvent(0, "console", recording_label_->text());
    return;
  }
  if (s.on && s.written == 0 && s.bytes == 0) {
    logEvent(0, "console", tr("recording what arrives to %1").arg(s.path));
  }
  recording_label_->setText(s.on ? tr("● REC %1 — %2 messages, %3 MB, %4 dropped")
                                       .arg(file)
                                       .arg(s.written)
                                       .arg(megabytes(s.bytes))
                                       .arg(s.dropped)
                                 : tr("recorded %1 messages to %2 (%3 MB, %4 dropped)")
                                       .arg(s.written)
                                       .arg(file, megabytes(s.bytes))
                                       .arg(s.dropped));
  if (!s.on) logEvent(0, "console", recording_label_->text());
}

void MainWindow::openRecording(const QString& path) {
  statusBar()->showMessage(tr("opening %1 …").arg(path));
  QMetaObject::invokeMethod(
      player_, [p = player_, path] { p->open(path); }, Qt::QueuedConnection);
}

void MainWindow::onPlaybackOpened(const PlaybackInfo& info) {
  playing_back_ = true;
  const QString file = QFileInfo(info.path).fileName();
  playback_bar_->setSource(file);
  playback_bar_->setRange(info.start, info.end);
  playback_bar_->setMarkers(info.markers);
  playback_bar_->setPosition(info.start);
  playback_bar_->setPlaying(false);
  playback_bar_->show();
  banner_->setText(tr("PLAYBACK of %1 — %2 frames, %3 s; not live (commands still go to the robot)")
                       .arg(file)
                       .arg(info.frames)
                       .arg(info.end - info.start, 0, 'f', 1));
  banner_->show();
  statusBar()->showMessage(tr("playing %1").arg(info.path), 5000);
  logEvent(0, "console",
           tr("playing %1 (%2 events on the timeline)").arg(info.path).arg(info.markers.size()));
  for (const QString& w : info.warnings) logEvent(0, "console", tr("%1: %2").arg(file, w));
}

void MainWindow::onPlaybackFailed(const QString& message) {
  // The player let go of any earlier recording: the views go back to the live robot.
  if (playing_back_) backToLive();
  statusBar()->showMessage(message);
  logEvent(0, "console", message);
}

void MainWindow::backToLive() {
  QMetaObject::invokeMethod(
      player_, [p = player_] { p->close(); }, Qt::QueuedConnection);
  playing_back_ = false;
  playback_bar_->hide();
  setBanner(banner_text_);
  statusBar()->showMessage(tr("live"), 3000);
}

}  // namespace heed::app::console
