// MainWindow: what arrives from the robot — telemetry snapshots, the link, command replies,
// the configuration — passed on to the views.
#include <QDateTime>
#include <QLabel>
#include <QPlainTextEdit>
#include <QStatusBar>
#include <QToolButton>

#include "app/console/main_window.h"
#include "core/fuzzy/fll/fll_importer.h"
#include "net/protocol.h"
#include "widgets/camera_view.h"
#include "widgets/fuzzy_inspector.h"
#include "widgets/link_view.h"
#include "widgets/membership_editor.h"
#include "widgets/people_model.h"
#include "widgets/plan_view_map_view.h"
#include "widgets/robot_view.h"
#include "widgets/skills_panel.h"

namespace heed::app::console {

void MainWindow::onSnapshot(const ConsoleSnapshot& s) {
  if (s.robot_protocol != 0 && s.robot_protocol != net::kProtocolVersion) {
    link_->setProtocolVersions(s.robot_protocol, net::kProtocolVersion);
    link_label_->setText(tr("robot speaks protocol v%1, this console v%2: not shown")
                             .arg(s.robot_protocol)
                             .arg(net::kProtocolVersion));
    return;
  }
  if (s.image) camera_->setImage(s.image->bgr);
  if (s.state) {
    state_ = *s.state;
    robot_->setState(*s.state);
    skills_->setEmergencyStopEngaged(s.state->emergency_stop);
    maps_->setRobotPose(s.state->pose);
    widgets::CameraFov fov;
    fov.heading = s.state->ptu.pan;
    fov.horizontal = camera_hfov_;
    fov.known = true;
    maps_->setCameraFov(fov);
  }
  if (s.maps) maps_->setMaps(*s.maps);
  if (s.perception) onPerception(*s.perception);
  if (s.faces && last_) people_model_->setPeople(last_->tracks, *s.faces);
  if (s.stats) link_->setStats(*s.stats);
  if (s.end_to_end_ms >= 0) link_->setEndToEndLatency(s.end_to_end_ms);
  for (const auto& e : s.events)
    logEvent(e.stamp, QString::fromStdString(e.source),
             QString::fromStdString(e.type + (e.text.empty() ? "" : ": " + e.text)));
  for (const auto& n : s.notices)
    if (n.code != 0)
      logEvent(n.stamp, QString::fromStdString(n.client),
               QString::fromStdString(n.command + " refused: " + n.message));
}

void MainWindow::onPerception(const core::PerceptionResult& r) {
  camera_->setPerception(r.candidates, r.tracks, r.faces);
  people_model_->setPeople(r.tracks, r.faces);
  maps_->setTracks(r.tracks);
  maps_->setCandidates(r.candidates);
  showBackground(r);
  inspector_->setReports(r.stamp, r.interest);
  for (const auto& rep : r.interest)
    if (rep.track_id == selected_) editor_->setPersonInputs(rep);
  // Nobody chosen yet: follow the most interested person.
  if (selected_ < 0 && !r.interest.empty()) {
    const core::InterestReport* best = &r.interest.front();
    for (const auto& rep : r.interest)
      if (rep.interest > best->interest) best = &rep;
    last_ = r;
    selectPerson(best->track_id);
  }
  last_ = r;
}

// The background source (heed-robot --detector background): registering or registered.
void MainWindow::showBackground(const core::PerceptionResult& r) {
  const bool shown = r.background_frames >= 0;
  background_label_->setVisible(shown);
  background_button_->setVisible(shown);
  if (!shown) return;
  if (r.background_registering) {
    background_label_->setText(
        tr("registering the background (%1 frames) — keep people out of view")
            .arg(r.background_frames));
    background_label_->setStyleSheet("QLabel { background: #b36b00; color: white; padding: 2px; }");
  } else {
    background_label_->setText(tr("background: %1 frames registered").arg(r.background_frames));
    background_label_->setStyleSheet(QString());
  }
  background_button_->setEnabled(!r.background_registering && !playing_back_);
}

void MainWindow::onLink(const net::LinkStatus& link) {
  link_->setLinkStatus(link);
  skills_->setLinkUp(link.up);
  if (!link.up && !ever_up_ && ++silent_ticks_ == 6) {  // ~3 s of heartbeats unanswered
    link_label_->setText(tr("no robot answers at %1 — is heed-robot running there? "
                            "(--robot HOST, or --telemetry / --commands) — still trying")
                             .arg(bridge_.endpoints().commands));
    logEvent(0, "console", link_label_->text());
  }
  if (link.up) ever_up_ = true;
  if (link.up && !link_up_) {
    link_label_->setText(tr("connected to %1").arg(bridge_.endpoints().commands));
    logEvent(0, "console", tr("connected to %1").arg(bridge_.endpoints().commands));
    bridge_.command("GetConfig", net::GetConfig{});
  } else if (!link.up && link_up_) {
    link_label_->setText(
        tr("disconnected from %1 — reconnecting …").arg(bridge_.endpoints().commands));
    logEvent(0, "console", tr("disconnected; reconnecting"));
    have_config_ = false;
  }
  link_up_ = link.up;
}

void MainWindow::onReply(const QString& tag, const net::Reply& r) {
  const QString msg = QString::fromStdString(r.message);
  if (r.code == net::ErrorCode::VersionMismatch) {
    link_label_->setText(tr("the robot speaks another protocol version: %1").arg(msg));
  }
  if (tag == "GetConfig") {
    if (r.ok() && r.config)
      onConfig(*r.config);
    else
      logEvent(0, "console", tr("GetConfig failed: %1").arg(msg));
    return;
  }
  if (tag == "SetTerm" || tag == "SetFuzzySystem") {
    if (r.ok())
      editor_->onApplied(static_cast<int>(r.system_version));
    else
      editor_->onRefused(msg);
    logEvent(0, "console", tr("%1: %2").arg(tag, msg));
    return;
  }
  skills_->setCommandState(tag, r.ok() ? widgets::CommandState::Ok : widgets::CommandState::Refused,
                           msg);
  if (!r.ok()) logEvent(0, "console", tr("%1 refused: %2").arg(tag, msg));
}

void MainWindow::onConfig(const net::Config& c) {
  have_config_ = true;
  if (c.camera.fx > 0) camera_hfov_ = widgets::horizontalFov(c.camera.fx, c.camera.width);
  std::vector<widgets::SonarMount> mounts;
  for (const auto& p : c.sonar_poses) mounts.push_back({p.x, p.y, p.angle});
  if (!mounts.empty()) robot_->setSonarMounts(mounts);
  skills_->setRobotSkills(c.skills);
  for (const auto& s : c.systems) {
    if (s.name != "interest") continue;
    auto parsed = core::fuzzy::parseFll(s.fll);
    inspector_->setSystem(parsed.spec);
    editor_->setRobotSystem(QString::fromStdString(s.fll), static_cast<int>(s.version));
  }
  if (!c.robot.empty())
    setWindowTitle(tr("heed console — %1").arg(QString::fromStdString(c.robot)));
}

void MainWindow::logEvent(double stamp, const QString& source, const QString& text) {
  const QString when = stamp > 0 ? QString::number(stamp, 'f', 2) + " s"
                                 : QDateTime::currentDateTime().toString("hh:mm:ss");
  events_->appendPlainText(QString("%1  %2  %3").arg(when, -10).arg(source, -14).arg(text));
}

}  // namespace heed::app::console
