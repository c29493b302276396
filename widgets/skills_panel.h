#pragma once
// The operator's controls: Look For Person, Face Person, Follow Person and Interact (the
// last three on the selected person), Stop, and a large Emergency Stop. Each skill's
// parameters are a small form filled with the defaults. Skill buttons are disabled while the
// link is down; the emergency stop never is (pressing it then is still tried and its
// outcome shown). Space engages the emergency stop from anywhere in the window (it never
// releases it: that takes the button). Each command shows pending, ok or refused with the
// robot's message. Once the robot's configuration arrives (setRobotSkills) the forms take the
// robot's own defaults and ranges (a value the operator typed is kept; one outside the range
// is refused as it is typed), and a skill the robot does not offer is disabled and says so.
// GUI thread only.
#include <map>

#include <QMap>
#include <QString>
#include <QWidget>

#include "net/command.h"
#include "net/telemetry_messages.h"

class QLabel;
class QLineEdit;
class QPushButton;
class QShortcut;

namespace heed::widgets {

enum class CommandState { None, Pending, Ok, Refused };

struct SkillParameter {
  QString key, label, default_value, unit;
};
struct SkillSpec {
  QString name;               // as the robot knows it, e.g. "LookForPerson"
  QString title;              // the button's text
  bool needs_person = false;  // acts on the selected person (adds track_id)
  std::vector<SkillParameter> parameters;
};
// The skills and their parameters with the defaults of core/README.md §10.
const std::vector<SkillSpec>& skillSpecs();

class SkillsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SkillsPanel(QWidget* parent = nullptr);

  static constexpr const char* kStop = "Stop";
  static constexpr const char* kEmergencyStop = "EmergencyStop";

  QPushButton* skillButton(const QString& name) const;
  QPushButton* stopButton() const { return stop_; }
  QPushButton* emergencyButton() const { return estop_; }
  QShortcut* emergencyShortcut() const { return shortcut_; }
  QLineEdit* parameterEdit(const QString& skill, const QString& key) const;
  QString commandText(const QString& key) const;  // the state shown beside a command
  bool linkUp() const { return link_up_; }

 public slots:
  void setLinkUp(bool up);
  void setSelectedPerson(int track_id);        // -1: none
  void setEmergencyStopEngaged(bool engaged);  // from the robot's state
  // The skills the robot offers, with their parameters (GetConfig).
  void setRobotSkills(const std::vector<heed::net::SkillInfo>& skills);
  // key: a skill name, kStop or kEmergencyStop.
  // How a command ended, as the robot tells every console ("StartSkill LookForPerson",
  // "StopSkill", "EmergencyStop engage" …): shown beside that command, with the issuing
  // console's name when it was another one. Other commands are ignored.
  void showNotice(const heed::net::CommandNotice& notice);
  void setClientName(const QString& name) { client_ = name; }
  void setCommandState(const QString& key, heed::widgets::CommandState state,
                       const QString& message = {});

 signals:
  void startSkill(const QString& name, const QMap<QString, QString>& params);
  void stopSkill();
  void emergencyStop(bool engage);

 private:
  QWidget* makeSkillBox(const SkillSpec& spec);
  QWidget* makeEmergencyBox();
  void startClicked(const SkillSpec& spec);
  void updateEnabled();

  struct SkillWidgets {
    QPushButton* button = nullptr;
    std::map<QString, QLineEdit*> edits;
  };
  std::map<QString, SkillWidgets> skills_;
  std::map<QString, QLabel*> states_;
  QPushButton* stop_ = nullptr;
  QPushButton* estop_ = nullptr;
  QShortcut* shortcut_ = nullptr;
  QLabel* person_ = nullptr;
  QLabel* link_ = nullptr;
  bool link_up_ = false;
  bool robot_known_ = false;         // setRobotSkills was called
  std::map<QString, bool> offered_;  // by the robot, per skill name
  bool engaged_ = false;
  int selected_ = -1;
  QString client_ = QStringLiteral("console");  // this console's name on the command link
};

}  // namespace heed::widgets
