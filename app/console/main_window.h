#pragma once
// The operator console's main window: every view as a dock (camera, plan-view maps, people,
// fuzzy inspector, membership editor, robot, skills, link, events), the named layouts
// "Operator", "Tuning" and "Demo", the selected person shared by every view, and the
// commands the views ask for sent through the ConsoleBridge. It records what arrives to MCAP
// and plays recordings back on a timeline (main_window_playback.cpp): while a recording plays,
// the views show it instead of the live robot, and a banner says so.
// Threading: GUI thread only.
#include <QMainWindow>
#include <QMap>
#include <QThread>

#include <optional>

#include "app/console/console_bridge.h"
#include "app/console/console_player.h"
#include "core/pipeline/perception_result.h"
#include "net/command.h"

class QDockWidget;
class QLabel;
class QPlainTextEdit;
class QToolButton;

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
class PlaybackBar;
}  // namespace heed::widgets

namespace heed::app::console {

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(ConsoleBridge& bridge, QWidget* parent = nullptr);
  ~MainWindow() override;
  void setBanner(const QString& text);    // empty: hidden (demo mode says so here)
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
  widgets::PlaybackBar* playbackBar() const { return playback_bar_; }
  bool inPlayback() const { return playing_back_; }
  QString recordingText() const;
  // The background source's status in the status bar ("" with the likelihood source), and
  // its "Register background" button (sends SetParameter perception.background.register 1).
  QString backgroundText() const;
  QToolButton* backgroundButton() const { return background_button_; }

 public slots:
  void selectPerson(int track_id);
  // Recording what arrives, and playing a recording back (main_window_playback.cpp).
  void startRecording(const QString& path);
  void stopRecording();
  void openRecording(const QString& path);
  void backToLive();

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
  void showBackground(const core::PerceptionResult& r);
  void onLink(const net::LinkStatus& link);
  void onReply(const QString& tag, const net::Reply& reply);
  void onConfig(const net::Config& config);
  void logEvent(double stamp, const QString& source, const QString& text);
  // Playback (main_window_playback.cpp).
  void buildPlayback();
  void buildRecordingMenu();
  void onRecording(const RecordingStatus& status);
  void onPlaybackOpened(const PlaybackInfo& info);
  void onPlaybackFailed(const QString& message);

  ConsoleBridge& bridge_;
  QLabel* banner_ = nullptr;
  QLabel* link_label_ = nullptr;
  QLabel* background_label_ = nullptr;
  QToolButton* background_button_ = nullptr;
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
  QString banner_text_;  // the live banner (demo), restored after a playback
  QThread player_thread_;
  ConsolePlayer* player_ = nullptr;
  widgets::PlaybackBar* playback_bar_ = nullptr;
  QLabel* recording_label_ = nullptr;
  bool playing_back_ = false;
};

}  // namespace heed::app::console
