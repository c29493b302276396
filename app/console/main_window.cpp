#include "app/console/main_window.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QSettings>
#include <QStatusBar>
#include <QToolButton>
#include <QVBoxLayout>

#include "widgets/camera_view.h"
#include "widgets/fuzzy_inspector.h"
#include "widgets/link_view.h"
#include "widgets/membership_editor.h"
#include "widgets/people_model.h"
#include "widgets/people_view.h"
#include "widgets/plan_view_map_view.h"
#include "widgets/robot_view.h"
#include "widgets/skills_panel.h"

namespace heed::app::console {

MainWindow::MainWindow(ConsoleBridge& bridge, QWidget* parent)
    : QMainWindow(parent), bridge_(bridge) {
  setWindowTitle(tr("heed console — %1").arg(bridge.endpoints().commands));
  setObjectName("heedConsole");
  setDockNestingEnabled(true);
  // The left column (robot, skills with the E-stop) runs the full height, so it fits a
  // 1080-pixel screen beside the bottom docks.
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(2, 2, 2, 2);
  banner_ = new QLabel(central);
  banner_->setAlignment(Qt::AlignCenter);
  banner_->setStyleSheet(
      "QLabel { background: #b36b00; color: white; font-weight: bold; padding: 4px; }");
  banner_->hide();
  camera_ = new widgets::CameraView(central);
  layout->addWidget(banner_);
  buildPlayback();
  layout->addWidget(playback_bar_);
  layout->addWidget(camera_, 1);
  setCentralWidget(central);
  buildDocks();
  buildMenus();
  buildRecordingMenu();
  connectViews();
  background_label_ = new QLabel(this);
  background_button_ = new QToolButton(this);
  background_button_->setText(tr("Register background"));
  background_button_->setToolTip(
      tr("The robot registers the room anew over its next frames: "
         "keep people out of view, what stands still becomes the room"));
  connect(background_button_, &QToolButton::clicked, this, [this] {
    bridge_.command("SetParameter", net::SetParameter{"perception.background.register", "1"});
  });
  statusBar()->addPermanentWidget(background_label_);
  statusBar()->addPermanentWidget(background_button_);
  background_label_->hide();
  background_button_->hide();
  link_label_ = new QLabel(tr("connecting to %1 …").arg(bridge.endpoints().commands), this);
  statusBar()->addPermanentWidget(link_label_);
  applyLayout("Operator");
}

bool MainWindow::restoreSavedLayout() {
  QSettings settings("heed", "console");
  return settings.contains("window/state") &&
         restoreState(settings.value("window/state").toByteArray());
}

QDockWidget* MainWindow::dock(const QString& title, QWidget* w, Qt::DockWidgetArea area) {
  auto* d = new QDockWidget(title, this);
  d->setObjectName(title);
  d->setWidget(w);
  addDockWidget(area, d);
  docks_[title] = d;
  return d;
}

void MainWindow::buildDocks() {
  maps_ = new widgets::PlanViewMapView(this);
  people_model_ = new widgets::PeopleModel(this);
  people_ = new widgets::PeopleView(people_model_, this);
  inspector_ = new widgets::FuzzyInspector(this);
  inspector_->setUnits({{"Distance", "m"}, {"Angle", "°"}, {"Attention", ""}, {"Interest", ""}});
  editor_ = new widgets::MembershipEditor(this);
  robot_ = new widgets::RobotView(this);
  skills_ = new widgets::SkillsPanel(this);
  link_ = new widgets::LinkView(this);
  link_->setEndpoint(bridge_.endpoints().commands);
  events_ = new QPlainTextEdit(this);
  events_->setReadOnly(true);
  events_->setMaximumBlockCount(2000);
  dock(tr("Plan-view maps"), maps_, Qt::RightDockWidgetArea);
  dock(tr("People"), people_, Qt::BottomDockWidgetArea);
  dock(tr("Fuzzy inspector"), inspector_, Qt::RightDockWidgetArea);
  dock(tr("Membership editor"), editor_, Qt::RightDockWidgetArea);
  dock(tr("Robot"), robot_, Qt::LeftDockWidgetArea);
  dock(tr("Skills"), skills_, Qt::LeftDockWidgetArea);
  dock(tr("Link"), link_, Qt::BottomDockWidgetArea);
  dock(tr("Events"), events_, Qt::BottomDockWidgetArea);
}

void MainWindow::buildMenus() {
  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (const QString& name : layoutNames())
    view->addAction(tr("%1 layout").arg(name), this, [this, name] { applyLayout(name); });
  view->addSeparator();
  for (QDockWidget* d : docks_) view->addAction(d->toggleViewAction());
}

void MainWindow::applyLayout(const QString& name) {
  // Operator: see people and steer the robot. Tuning: the fuzzy reasoning large, the editor
  // beside it. Demo: camera, maps and the interest, for an audience. Each places its docks
  // anew, so a layout looks the same whatever was moved before.
  struct Place {
    QString dock;
    Qt::DockWidgetArea area;
  };
  const QMap<QString, std::vector<Place>> layouts = {
      {"Operator",
       {{tr("Robot"), Qt::LeftDockWidgetArea},
        {tr("Skills"), Qt::LeftDockWidgetArea},
        {tr("Plan-view maps"), Qt::RightDockWidgetArea},
        {tr("People"), Qt::BottomDockWidgetArea},
        {tr("Link"), Qt::BottomDockWidgetArea},
        {tr("Events"), Qt::BottomDockWidgetArea}}},
      {"Tuning",
       {{tr("Skills"), Qt::LeftDockWidgetArea},
        {tr("Fuzzy inspector"), Qt::RightDockWidgetArea},
        {tr("Membership editor"), Qt::RightDockWidgetArea},
        {tr("People"), Qt::BottomDockWidgetArea},
        {tr("Events"), Qt::BottomDockWidgetArea}}},
      {"Demo",
       {{tr("Skills"), Qt::LeftDockWidgetArea},
        {tr("Plan-view maps"), Qt::RightDockWidgetArea},
        {tr("People"), Qt::BottomDockWidgetArea},
        {tr("Fuzzy inspector"), Qt::BottomDockWidgetArea}}}};
  const std::vector<Place> places = layouts.value(name, layouts["Operator"]);
  for (QDockWidget* d : docks_) d->hide();
  QDockWidget* previous = nullptr;
  Qt::DockWidgetArea previous_area = Qt::NoDockWidgetArea;
  for (const Place& p : places) {
    QDockWidget* d = docks_[p.dock];
    d->setFloating(false);
    if (previous && previous_area == p.area) {
      // Side by side along the bottom and on the right in Tuning; stacked on the left.
      const bool across = p.area == Qt::BottomDockWidgetArea ||
                          (name == "Tuning" && p.area == Qt::RightDockWidgetArea);
      splitDockWidget(previous, d, across ? Qt::Horizontal : Qt::Vertical);
    } else {
      addDockWidget(p.area, d);
    }
    d->show();
    previous = d;
    previous_area = p.area;
  }
  if (name == "Tuning")
    resizeDocks({docks_[tr("Fuzzy inspector")], docks_[tr("Membership editor")]}, {720, 440},
                Qt::Horizontal);
  else
    resizeDocks({docks_[tr("Plan-view maps")]}, {560}, Qt::Horizontal);
  resizeDocks({docks_[tr("Skills")]}, {300}, Qt::Horizontal);
}

void MainWindow::setBanner(const QString& text) {
  banner_text_ = text;
  if (playing_back_) return;  // the playback banner stays until the operator goes back to live
  banner_->setText(text);
  banner_->setVisible(!text.isEmpty());
}

void MainWindow::connectViews() {
  connect(camera_, &widgets::CameraView::personSelected, this, &MainWindow::selectPerson);
  connect(people_, &widgets::PeopleView::personSelected, this, &MainWindow::selectPerson);
  connect(&bridge_, &ConsoleBridge::snapshot, this, [this](const ConsoleSnapshot& s) {
    if (!playing_back_) onSnapshot(s);  // a playing recording owns the views
  });
  connect(&bridge_, &ConsoleBridge::recording, this, &MainWindow::onRecording);
  connect(&bridge_, &ConsoleBridge::link, this, &MainWindow::onLink);
  connect(&bridge_, &ConsoleBridge::replied, this, &MainWindow::onReply);
  connect(&bridge_, &ConsoleBridge::failed, this, [this](const QString& m) {
    logEvent(0, "console", m);
    statusBar()->showMessage(m);
  });
  connect(skills_, &widgets::SkillsPanel::startSkill, this,
          [this](const QString& name, const QMap<QString, QString>& params) {
            net::StartSkill s{name.toStdString(), {}};
            for (auto it = params.begin(); it != params.end(); ++it)
              if (!it.value().isEmpty())
                s.parameters[it.key().toStdString()] = it.value().toStdString();
            bridge_.command(name, s);
          });
  connect(skills_, &widgets::SkillsPanel::stopSkill, this,
          [this] { bridge_.command(widgets::SkillsPanel::kStop, net::StopSkill{}); });
  connect(skills_, &widgets::SkillsPanel::emergencyStop, this, [this](bool engage) {
    bridge_.command(widgets::SkillsPanel::kEmergencyStop, net::EmergencyStop{engage});
  });
  connect(editor_, &widgets::MembershipEditor::applyRequested, this,
          [this](const net::SetTerm& t) { bridge_.command("SetTerm", t); });
  connect(editor_, &widgets::MembershipEditor::applySystemRequested, this,
          [this](const net::SetFuzzySystem& s) { bridge_.command("SetFuzzySystem", s); });
}

void MainWindow::selectPerson(int id) {
  if (id == selected_) return;
  selected_ = id;
  camera_->selectPerson(id);
  people_->selectPerson(id);
  maps_->selectPerson(id);
  inspector_->selectPerson(id);
  skills_->setSelectedPerson(id);
  if (last_) {
    bool found = false;
    for (const auto& r : last_->interest)
      if (r.track_id == id) {
        editor_->setPersonInputs(r);
        found = true;
      }
    if (!found) editor_->clearPersonInputs();
  }
}

void MainWindow::closeEvent(QCloseEvent* event) {
  QSettings settings("heed", "console");
  settings.setValue("window/state", saveState());
  event->accept();
}

QString MainWindow::linkText() const { return link_label_->text(); }
QString MainWindow::eventsText() const { return events_->toPlainText(); }
QString MainWindow::backgroundText() const {
  return background_label_->isVisible() ? background_label_->text() : QString();
}

}  // namespace heed::app::console
