#include "widgets/skills_panel.h"

#include <QDoubleValidator>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QShortcut>
#include <QVBoxLayout>

namespace heed::widgets {

const std::vector<SkillSpec>& skillSpecs() {
  static const std::vector<SkillSpec> kSkills = {
      {"LookForPerson",
       "Look For Person",
       false,
       {{"near", "only people nearer (d_l)", "2.0", "m"},
        {"amplitude_deg", "PTU sweep ±", "60", "°"}}},
      {"FacePerson", "Face Person", true, {}},
      {"FollowPerson", "Follow Person", true, {{"distance", "keep distance (d_fp)", "0.8", "m"}}},
      {"Interact",
       "Interact",
       false,
       {{"look_near", "face when nearer", "0.8", "m"},
        {"far", "follow beyond", "1.0", "m"},
        {"lost_timeout", "look again after lost for", "2.0", "s"}}},
  };
  return kSkills;
}

SkillsPanel::SkillsPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  person_ = new QLabel(this);
  link_ = new QLabel(tr("Link to the robot is down: skills cannot be sent"), this);
  link_->setStyleSheet(QStringLiteral("color: white; background: #b00; padding: 4px"));
  layout->addWidget(makeEmergencyBox());
  layout->addWidget(link_);
  layout->addWidget(person_);
  for (const SkillSpec& s : skillSpecs()) layout->addWidget(makeSkillBox(s));
  auto* stop_row = new QHBoxLayout;
  stop_ = new QPushButton(tr("Stop skill"), this);
  stop_->setToolTip(tr("Stop the active skill (the robot halts its behaviours)"));
  auto* stop_state = new QLabel(this);
  states_[kStop] = stop_state;
  stop_row->addWidget(stop_);
  stop_row->addWidget(stop_state, 1);
  layout->addLayout(stop_row);
  layout->addStretch(1);
  connect(stop_, &QPushButton::clicked, this, [this] {
    setCommandState(kStop, CommandState::Pending);
    emit stopSkill();
  });
  setSelectedPerson(-1);
  setLinkUp(false);
}

QWidget* SkillsPanel::makeEmergencyBox() {
  auto* box = new QWidget(this);
  auto* layout = new QVBoxLayout(box);
  layout->setContentsMargins(0, 0, 0, 0);
  estop_ = new QPushButton(box);
  estop_->setMinimumHeight(64);
  QFont f = estop_->font();
  f.setBold(true);
  f.setPointSizeF(f.pointSizeF() * 1.5);
  estop_->setFont(f);
  auto* state = new QLabel(box);
  states_[kEmergencyStop] = state;
  layout->addWidget(estop_);
  layout->addWidget(state);
  connect(estop_, &QPushButton::clicked, this, [this] {
    setCommandState(kEmergencyStop, CommandState::Pending);
    emit emergencyStop(!engaged_);
  });
  // Space anywhere in the window engages (never releases) the stop.
  shortcut_ = new QShortcut(QKeySequence(Qt::Key_Space), this);
  shortcut_->setContext(Qt::WindowShortcut);
  connect(shortcut_, &QShortcut::activated, this, [this] {
    setCommandState(kEmergencyStop, CommandState::Pending);
    emit emergencyStop(true);
  });
  setEmergencyStopEngaged(false);
  return box;
}

QWidget* SkillsPanel::makeSkillBox(const SkillSpec& spec) {
  auto* box = new QGroupBox(this);
  auto* form = new QFormLayout(box);
  SkillWidgets& w = skills_[spec.name];
  w.button = new QPushButton(spec.title, box);
  w.button->setMinimumHeight(30);
  auto* state = new QLabel(box);
  state->setWordWrap(true);
  states_[spec.name] = state;
  form->addRow(w.button, state);
  for (const SkillParameter& p : spec.parameters) {
    auto* edit = new QLineEdit(p.default_value, box);
    edit->setValidator(new QDoubleValidator(edit));
    edit->setMaximumWidth(90);
    edit->setPlaceholderText(p.default_value);
    w.edits[p.key] = edit;
    auto* row = new QHBoxLayout;
    row->addWidget(edit);
    row->addWidget(new QLabel(p.unit, box));
    row->addStretch(1);
    form->addRow(p.label, row);
  }
  connect(w.button, &QPushButton::clicked, this, [this, spec] { startClicked(spec); });
  return box;
}

void SkillsPanel::startClicked(const SkillSpec& spec) {
  QMap<QString, QString> params;
  for (const auto& [key, edit] : skills_[spec.name].edits) {
    if (!edit->text().trimmed().isEmpty() && !edit->hasAcceptableInput()) {
      // Outside the robot's range (or not a number): say so here rather than send it.
      const auto* v = qobject_cast<const QDoubleValidator*>(edit->validator());
      setCommandState(spec.name, CommandState::Refused,
                      v ? tr("%1 must be from %2 to %3").arg(key).arg(v->bottom()).arg(v->top())
                        : tr("%1 is not a number").arg(key));
      return;
    }
    params[key] =
        edit->text().trimmed().isEmpty() ? edit->placeholderText() : edit->text().trimmed();
  }
  if (spec.needs_person) params[QStringLiteral("track_id")] = QString::number(selected_);
  setCommandState(spec.name, CommandState::Pending);
  emit startSkill(spec.name, params);
}

QPushButton* SkillsPanel::skillButton(const QString& name) const {
  const auto it = skills_.find(name);
  return it == skills_.end() ? nullptr : it->second.button;
}

QLineEdit* SkillsPanel::parameterEdit(const QString& skill, const QString& key) const {
  const auto it = skills_.find(skill);
  if (it == skills_.end()) return nullptr;
  const auto e = it->second.edits.find(key);
  return e == it->second.edits.end() ? nullptr : e->second;
}

QString SkillsPanel::commandText(const QString& key) const {
  const auto it = states_.find(key);
  return it == states_.end() ? QString() : it->second->text();
}

void SkillsPanel::setLinkUp(bool up) {
  link_up_ = up;
  updateEnabled();
}

void SkillsPanel::setSelectedPerson(int track_id) {
  selected_ = track_id;
  person_->setText(track_id < 0 ? tr("No person selected: Face, Follow and Interact need one")
                                : tr("Selected person: <b>#%1</b>").arg(track_id));
  updateEnabled();
}

void SkillsPanel::updateEnabled() {
  link_->setVisible(!link_up_);
  for (const SkillSpec& s : skillSpecs()) {
    QPushButton* b = skills_[s.name].button;
    const bool offered = !robot_known_ || offered_[s.name];
    b->setEnabled(link_up_ && offered && (!s.needs_person || selected_ >= 0));
    b->setToolTip(!link_up_  ? tr("The link to the robot is down")
                  : !offered ? tr("This robot does not offer %1").arg(s.name)
                  : (s.needs_person && selected_ < 0) ? tr("Select a person first")
                                                      : QString());
  }
  stop_->setEnabled(link_up_);
}

void SkillsPanel::setRobotSkills(const std::vector<net::SkillInfo>& skills) {
  robot_known_ = true;
  offered_.clear();
  for (const net::SkillInfo& info : skills) {
    const QString name = QString::fromStdString(info.name);
    offered_[name] = true;
    auto it = skills_.find(name);
    if (it == skills_.end()) continue;
    for (const net::ParameterInfo& p : info.parameters) {
      auto e = it->second.edits.find(QString::fromStdString(p.key));
      if (e == it->second.edits.end()) continue;
      QLineEdit* edit = e->second;
      bool number = false;
      const double value = QString::fromStdString(p.value).toDouble(&number);
      if (!number) continue;
      const QString robot_default = QString::number(value, 'g', 6);
      // Untouched (still showing the default it had): the robot's default replaces it.
      if (edit->text().trimmed().isEmpty() || edit->text() == edit->placeholderText())
        edit->setText(robot_default);
      edit->setPlaceholderText(robot_default);
      if (p.max > p.min) {
        auto* v = new QDoubleValidator(p.min, p.max, 3, edit);
        v->setNotation(QDoubleValidator::StandardNotation);
        edit->setValidator(v);
      }
      edit->setToolTip(
          tr("%1 — the robot's default %2 %3, from %4 to %5")
              .arg(QString::fromStdString(p.help), robot_default, QString::fromStdString(p.unit))
              .arg(p.min)
              .arg(p.max));
    }
  }
  for (const SkillSpec& s : skillSpecs()) {
    if (!offered_[s.name])
      states_[s.name]->setText(tr("<span style='color:#666'>not offered by this robot</span>"));
  }
  updateEnabled();
}

void SkillsPanel::setEmergencyStopEngaged(bool engaged) {
  engaged_ = engaged;
  estop_->setText(engaged ? tr("RELEASE EMERGENCY STOP") : tr("EMERGENCY STOP  (Space)"));
  estop_->setStyleSheet(engaged
                            ? QStringLiteral("QPushButton { background: #e0a000; color: black; }")
                            : QStringLiteral("QPushButton { background: #d00000; color: white; }"));
}

void SkillsPanel::showNotice(const net::CommandNotice& notice) {
  const QStringList words =
      QString::fromStdString(notice.command).split(QLatin1Char(' '), Qt::SkipEmptyParts);
  if (words.isEmpty()) return;
  QString key;
  if (words[0] == QLatin1String("StartSkill") && words.size() > 1)
    key = words[1];
  else if (words[0] == QLatin1String("StopSkill"))
    key = QString::fromLatin1(kStop);
  else if (words[0] == QLatin1String("EmergencyStop"))
    key = QString::fromLatin1(kEmergencyStop);
  else
    return;
  QString message = QString::fromStdString(notice.message);
  const QString client = QString::fromStdString(notice.client);
  if (!client.isEmpty() && client != client_)
    message = message.isEmpty() ? tr("by %1").arg(client) : tr("%1 (by %2)").arg(message, client);
  setCommandState(key, notice.code == 0 ? CommandState::Ok : CommandState::Refused, message);
}

void SkillsPanel::setCommandState(const QString& key, CommandState state, const QString& message) {
  const auto it = states_.find(key);
  if (it == states_.end()) return;
  QString text;
  switch (state) {
    case CommandState::None:
      break;
    case CommandState::Pending:
      text = tr("<span style='color:#666'>pending…</span>");
      break;
    case CommandState::Ok:
      text = tr("<span style='color:#070'>ok</span>") +
             (message.isEmpty() ? QString() : QStringLiteral(": ") + message.toHtmlEscaped());
      break;
    case CommandState::Refused:
      text = tr("<span style='color:#b00'>refused: %1</span>").arg(message.toHtmlEscaped());
      break;
  }
  it->second->setText(text);
}

}  // namespace heed::widgets
