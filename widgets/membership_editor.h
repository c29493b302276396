#pragma once
// Edits the membership functions of the robot's fuzzy system: pick a variable and a term,
// drag a vertex of its shape (it cannot pass its neighbours) or type its parameters, undo and
// redo, and see at once what the edit does to the selected person's interest (a local copy of
// the engine evaluated on their current inputs) before applying. Apply sends each changed
// term as a net::SetTerm (or the whole FLL when more than parameters changed); the editor
// shows the edit pending, then applied with the robot's new version, or refused with the
// robot's reason. FLL import/export uses core's FLL reader/writer. GUI thread only.
#include <optional>
#include <vector>

#include <QUndoStack>
#include <QWidget>

#include "core/fuzzy/engine.h"
#include "core/fuzzy/engine_spec.h"
#include "core/interest/interest_report.h"
#include "net/command.h"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;

namespace heed::widgets {

class MembershipPlot;

class MembershipEditor : public QWidget {
  Q_OBJECT
 public:
  enum class ApplyState { Idle, Pending, Applied, Refused };

  explicit MembershipEditor(QWidget* parent = nullptr);

  const core::fuzzy::EngineSpec& workingSpec() const { return spec_; }
  const core::fuzzy::EngineSpec& robotSpec() const { return robot_spec_; }
  bool modified() const;
  ApplyState applyState() const { return state_; }
  int robotVersion() const { return robot_version_; }
  QString statusText() const;
  QString previewText() const;
  std::optional<double> previewInterest() const { return preview_; }  // with the edits
  MembershipPlot* plot() const { return plot_; }
  QUndoStack* undoStack() { return &undo_; }
  QPushButton* applyButton() const { return apply_; }
  const std::vector<QDoubleSpinBox*>& parameterBoxes() const { return boxes_; }

  // Selects a variable and a term by name (false if unknown).
  bool selectTerm(const QString& variable, const QString& term);
  // Replaces the working copy by an FLL text (one undo step); false with the problems shown.
  bool importFll(const QString& text);
  QString exportFll() const;  // the working copy as FLL

 public slots:
  // The system running on the robot, e.g. from GetConfig. Local edits that were not applied
  // are kept (they are compared against the new system), unless none were made.
  void setRobotSystem(const QString& fll, int version);
  // The selected person's current inputs, taken from their interest report.
  void setPersonInputs(const heed::core::InterestReport& report);
  void clearPersonInputs();
  void onApplied(int version);
  void onRefused(const QString& reason);
  void apply();
  void revertToRobot();

 signals:
  void applyRequested(const heed::net::SetTerm& edit);
  void applySystemRequested(const heed::net::SetFuzzySystem& system);

 private:
  void buildUi();
  void setSpec(const core::fuzzy::EngineSpec& spec);  // the undo commands' way in
  void pushEdit(const core::fuzzy::EngineSpec& after, const QString& text, int merge_key = -1);
  void variableChosen(int variable);
  void termChosen(int term);
  void showTerm(int variable, int term);  // combos, plot and parameter boxes
  void rebuildParameterBoxes();
  void parameterTyped(int parameter, double value);
  void formulaTyped(const QString& text);
  void termDragged(int term, const std::vector<double>& params);
  void termDropped(int term, const std::vector<double>& before, const std::vector<double>& after);
  void refresh();  // plot, boxes, preview, status, buttons
  void updatePreview(const core::fuzzy::EngineSpec& spec);
  std::optional<double> evaluate(const core::fuzzy::EngineSpec& spec, QString* problem) const;
  void setStatus(ApplyState state, const QString& text);
  void openFll();
  void saveFll();

  core::fuzzy::EngineSpec robot_spec_, spec_;
  int robot_version_ = -1;
  std::vector<std::pair<std::string, double>> inputs_;  // the selected person's, by variable
  int person_ = -1;
  double robot_interest_ = -1;
  std::optional<double> preview_;
  QString preview_text_, status_text_, problems_;
  ApplyState state_ = ApplyState::Idle;
  int pending_ = 0;
  int variable_ = -1, term_ = -1;
  int shown_variable_ = -1, shown_term_ = -1;  // what the parameter boxes belong to
  QUndoStack undo_;

  QComboBox* variables_ = nullptr;
  QComboBox* terms_ = nullptr;
  QLabel* type_ = nullptr;
  MembershipPlot* plot_ = nullptr;
  QFormLayout* form_ = nullptr;
  std::vector<QDoubleSpinBox*> boxes_;
  QLineEdit* formula_ = nullptr;  // a Function term's formula, else none
  QLabel* preview_label_ = nullptr;
  QLabel* status_label_ = nullptr;
  QPushButton* apply_ = nullptr;
  QPushButton* revert_ = nullptr;
};

}  // namespace heed::widgets
