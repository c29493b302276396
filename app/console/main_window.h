#pragma once
// The operator console's main window: every view as a dock (camera, plan-view maps, people,
// fuzzy inspector, membership editor, robot, skills, link, events), the named layouts
// "Operator", "Tuning" and "Demo", the selected person shared by every view, and the
// commands the views ask for sent through the ConsoleBridge.
// Threading: GUI thread only.
#include <QMainWindow>
#include <QMap>

#include <optional>

#include "app/console/console_bridge.h"
#include "core/pipeline/perception_result.h"
#include "net/command.h"

class QDockWidget;
class QLabel;
class QPlainTextEdit;

namespace heed::widgets {
class CameraView;
class PlanViewMapView;
class PeopleModel;
class PeopleView;
class FuzzyInspector;
class MembershipEditor;
class RobotView;
class SkillsPanel;
class LinkView;
}  // namespace heed::widgets

namespace heed::app::console {

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(ConsoleBridge& bridge, QWidget* parent = nullptr);
  void setBanner(const QString& text);  // empty: hidden (demo mode says so here)
  void applyLayout(const QString& name);  // "Operator", "Tuning" or "Demo"
  bool restoreSavedLayout();  // the docks as the operator left them last time; false if none
  QStringList layoutNames() const { return {"Operator", "Tuning", "Demo"}; }
  int selectedPerson() const { return selected_; }
  // For tests and the screenshot: the views.
  widgets::CameraView* camera() const { return camera_; }
  widgets::PlanViewMapView* maps() const { return maps_; }
  widgets::PeopleModel* people() const { return people_model_; }
  widgets::FuzzyInspector* inspector() const { return inspector_; }
  widgets::MembershipEditor* editor() const { return editor_; }
  widgets::SkillsPanel* skills() const { return skills_; }
  widgets::RobotView* robotView() const { return robot_; }
  QString linkText() const;
  QString eventsText() const;
  const std::optional<core::PerceptionResult>& lastPerception() const { return last_; }
  const std::optional<net::RobotState>& lastState() const { return state_; }

 public slots:
  void selectPerson(int track_id);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildDocks();
  void buildMenus();
  void connectViews();
  QDockWidget* dock(const QString& title, QWidget* w, Qt::DockWidgetArea area);
  // Telemetry and replies (main_window_feed.cpp).
  void onSnapshot(const ConsoleSnapshot& s);
  void onPerception(const core::PerceptionResult& r);
  void onLink(const net::LinkStatus& link);
  void onReply(const QString& tag, const net::Reply& reply);
  void onConfig(const net::Config& config);
  void logEvent(double stamp, const QString& source, const QString& text);

  ConsoleBridge& bridge_;
  QLabel* banner_ = nullptr;
  QLabel* link_label_ = nullptr;
  widgets::CameraView* camera_ = nullptr;
  widgets::PlanViewMapView* maps_ = nullptr;
  widgets::PeopleModel* people_model_ = nullptr;
  widgets::PeopleView* people_ = nullptr;
  widgets::FuzzyInspector* inspector_ = nullptr;
  widgets::MembershipEditor* editor_ = nullptr;
  widgets::RobotView* robot_ = nullptr;
  widgets::SkillsPanel* skills_ = nullptr;
  widgets::LinkView* link_ = nullptr;
  QPlainTextEdit* events_ = nullptr;
  QMap<QString, QDockWidget*> docks_;
  int selected_ = -1;
  bool link_up_ = false;
  bool ever_up_ = false;
  int silent_ticks_ = 0;  // link reports without an answer before the first connection
  bool have_config_ = false;
  std::optional<core::PerceptionResult> last_;
  std::optional<net::RobotState> state_;
  double camera_hfov_ = 1.0;
};

}  // namespace heed::app::console
