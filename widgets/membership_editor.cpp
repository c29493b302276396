#include "widgets/membership_editor.h"

#include <algorithm>
#include <cmath>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "core/fuzzy/fll/fll_exporter.h"
#include "core/fuzzy/fll/fll_importer.h"
#include "widgets/membership_plot.h"
#include "widgets/spec_diff.h"
#include "widgets/spec_edit_command.h"
#include "widgets/term_vertices.h"

namespace heed::widgets {

namespace fz = core::fuzzy;

namespace {
// Live edits on the robot require every vertex inside its variable's range: check the same.
fz::BuildOptions liveEditOptions() {
  fz::BuildOptions o;
  o.require_inside_range = true;
  return o;
}
QString signedNumber(double v) {
  return (v >= 0 ? QStringLiteral("+") : QString(QChar(0x2212))) +
         QString::number(std::abs(v), 'f', 3);
}
}  // namespace

MembershipEditor::MembershipEditor(QWidget* parent) : QWidget(parent) {
  buildUi();
  refresh();
}

void MembershipEditor::buildUi() {
  variables_ = new QComboBox(this);
  terms_ = new QComboBox(this);
  type_ = new QLabel(this);
  plot_ = new MembershipPlot(this);
  plot_->setEditable(true);
  plot_->setMinimumHeight(180);
  form_ = new QFormLayout;
  preview_label_ = new QLabel(this);
  preview_label_->setWordWrap(true);
  status_label_ = new QLabel(this);
  status_label_->setWordWrap(true);
  status_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* undo = new QPushButton(tr("Undo"), this);
  auto* redo = new QPushButton(tr("Redo"), this);
  undo->setShortcut(QKeySequence::Undo);
  redo->setShortcut(QKeySequence::Redo);
  revert_ = new QPushButton(tr("Revert to robot"), this);
  revert_->setToolTip(tr("Drop the local edits: back to the system running on the robot"));
  auto* open = new QPushButton(tr("Import FLL…"), this);
  auto* save = new QPushButton(tr("Export FLL…"), this);
  apply_ = new QPushButton(tr("Apply to robot"), this);
  apply_->setDefault(true);

  auto* pick = new QHBoxLayout;
  pick->addWidget(new QLabel(tr("Variable"), this));
  pick->addWidget(variables_, 1);
  pick->addWidget(new QLabel(tr("Term"), this));
  pick->addWidget(terms_, 1);
  pick->addWidget(type_);
  auto* buttons = new QHBoxLayout;  // two rows, so the editor fits beside the inspector
  for (QPushButton* b : {undo, redo, revert_}) buttons->addWidget(b);
  buttons->addStretch(1);
  auto* files = new QHBoxLayout;
  for (QPushButton* b : {open, save}) files->addWidget(b);
  files->addStretch(1);
  files->addWidget(apply_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(pick);
  layout->addWidget(plot_, 1);
  layout->addLayout(form_);
  layout->addWidget(preview_label_);
  layout->addLayout(buttons);
  layout->addLayout(files);
  layout->addWidget(status_label_);

  connect(variables_, &QComboBox::currentIndexChanged, this, [this](int v) { variableChosen(v); });
  connect(terms_, &QComboBox::currentIndexChanged, this, [this](int t) { termChosen(t); });
  connect(plot_, &MembershipPlot::termSelected, this,
          [this](int t) { terms_->setCurrentIndex(t); });
  connect(plot_, &MembershipPlot::termDragged, this, &MembershipEditor::termDragged);
  connect(plot_, &MembershipPlot::termEdited, this, &MembershipEditor::termDropped);
  connect(undo, &QPushButton::clicked, &undo_, &QUndoStack::undo);
  connect(redo, &QPushButton::clicked, &undo_, &QUndoStack::redo);
  connect(&undo_, &QUndoStack::canUndoChanged, undo, &QPushButton::setEnabled);
  connect(&undo_, &QUndoStack::canRedoChanged, redo, &QPushButton::setEnabled);
  undo->setEnabled(false);
  redo->setEnabled(false);
  connect(revert_, &QPushButton::clicked, this, &MembershipEditor::revertToRobot);
  connect(open, &QPushButton::clicked, this, &MembershipEditor::openFll);
  connect(save, &QPushButton::clicked, this, &MembershipEditor::saveFll);
  connect(apply_, &QPushButton::clicked, this, &MembershipEditor::apply);
}

bool MembershipEditor::modified() const { return !sameSpec(spec_, robot_spec_); }

QString MembershipEditor::statusText() const { return status_label_->text(); }
QString MembershipEditor::previewText() const { return preview_label_->text(); }

void MembershipEditor::setRobotSystem(const QString& fll, int version) {
  auto parsed = fz::importFll(fll.toStdString());
  if (!parsed.ok()) {
    setStatus(
        ApplyState::Refused,
        tr("The robot's system does not read: %1").arg(QString::fromStdString(parsed.message())));
    return;
  }
  const bool keep_edits = modified() && state_ != ApplyState::Pending && robot_version_ >= 0;
  robot_spec_ = parsed->spec();
  robot_version_ = version;
  if (!keep_edits) {
    undo_.clear();
    setSpec(robot_spec_);
  } else {
    refresh();
  }
  if (state_ != ApplyState::Pending)
    setStatus(state_ == ApplyState::Applied ? state_ : ApplyState::Idle,
              keep_edits ? tr("Robot system version %1 received; your edits are kept").arg(version)
                         : tr("Robot system version %1").arg(version));
}

void MembershipEditor::setSpec(const fz::EngineSpec& spec) {
  // Keep showing the same variable and term (by name) across edits, undo and imports.
  const bool had = variable_ >= 0 && variable_ < variableCount(spec_);
  const std::string variable = had ? variableName(spec_, variable_) : std::string();
  const std::string term =
      had && term_ >= 0 && term_ < static_cast<int>(termsOf(spec_, variable_).size())
          ? termsOf(spec_, variable_)[size_t(term_)].name
          : std::string();
  spec_ = spec;
  {
    const QSignalBlocker block(variables_);
    variables_->clear();
    for (int v = 0; v < variableCount(spec_); ++v)
      variables_->addItem(
          QStringLiteral("%1 (%2)").arg(QString::fromStdString(variableName(spec_, v)),
                                        isOutput(spec_, v) ? tr("output") : tr("input")));
  }
  int v = variableCount(spec_) > 0 ? 0 : -1, t = -1;
  for (int i = 0; i < variableCount(spec_); ++i)
    if (variableName(spec_, i) == variable) v = i;
  if (v >= 0) {
    const auto& ts = termsOf(spec_, v);
    t = ts.empty() ? -1 : 0;
    for (int i = 0; i < static_cast<int>(ts.size()); ++i)
      if (ts[size_t(i)].name == term) t = i;
  }
  showTerm(v, t);
  refresh();
}

bool MembershipEditor::selectTerm(const QString& variable, const QString& term) {
  for (int v = 0; v < variableCount(spec_); ++v) {
    if (QString::fromStdString(variableName(spec_, v)) != variable) continue;
    const auto& ts = termsOf(spec_, v);
    for (int t = 0; t < static_cast<int>(ts.size()); ++t) {
      if (QString::fromStdString(ts[size_t(t)].name) != term) continue;
      showTerm(v, t);
      return true;
    }
  }
  return false;
}

void MembershipEditor::variableChosen(int v) { showTerm(v, 0); }

void MembershipEditor::termChosen(int t) { showTerm(variable_, t); }

void MembershipEditor::showTerm(int v, int t) {
  if (v < 0 || v >= variableCount(spec_)) {
    variable_ = term_ = -1;
    rebuildParameterBoxes();
    return;
  }
  const auto& ts = termsOf(spec_, v);
  t = ts.empty() ? -1 : std::clamp(t, 0, static_cast<int>(ts.size()) - 1);
  const bool new_variable = v != variable_ || terms_->count() != static_cast<int>(ts.size());
  variable_ = v;
  term_ = t;
  const QSignalBlocker b1(variables_), b2(terms_);
  variables_->setCurrentIndex(v);
  if (new_variable) {
    terms_->clear();
    for (const auto& term : ts) terms_->addItem(QString::fromStdString(term.name));
  }
  terms_->setCurrentIndex(t);
  plot_->setVariable(QString::fromStdString(variableName(spec_, v)), variableMinimum(spec_, v),
                     variableMaximum(spec_, v), ts);
  // The robot's shapes of this variable (another variable's would be drawn on this axis).
  const bool comparable =
      v < variableCount(robot_spec_) && variableName(robot_spec_, v) == variableName(spec_, v);
  plot_->setReferenceTerms(comparable ? termsOf(robot_spec_, v) : std::vector<fz::Term>{});
  plot_->setSelectedTerm(t);
  const auto unit = interestUnits().find(QString::fromStdString(variableName(spec_, v)));
  plot_->setUnit(unit == interestUnits().end() ? QString() : unit->second);
  plot_->setInput(std::nullopt);
  for (const auto& [name, value] : inputs_)
    if (name == variableName(spec_, v)) plot_->setInput(value);
  rebuildParameterBoxes();
}

namespace {
// The variable's range and a span either side: wide enough for any valid edit, and the box stays
// as narrow as its numbers (a ±1e9 range made the editor wider than the screen).
void setParameterRange(QDoubleSpinBox* box, fz::TermParameter::Kind kind, double lo, double hi) {
  const double span = hi - lo;
  using Kind = fz::TermParameter::Kind;
  switch (kind) {
    case Kind::Position:
      box->setRange(lo - span, hi + span);
      break;
    case Kind::Width:
      box->setRange(span * 1e-3, 2 * span);
      break;
    case Kind::Slope:
      box->setRange(-1000.0 / span, 1000.0 / span);
      break;
    case Kind::Height:
      box->setRange(0.0, 1.0);
      break;
    case Kind::Value:
      box->setRange(-1e6, 1e6);
      break;
  }
}
}  // namespace

void MembershipEditor::rebuildParameterBoxes() {
  const bool valid =
      variable_ >= 0 && term_ >= 0 && term_ < static_cast<int>(termsOf(spec_, variable_).size());
  if (valid && (!boxes_.empty() || formula_)) {
    // Same shape as shown: only the numbers change. This also keeps the spin box (or formula
    // field) alive that is emitting the edit being applied.
    const fz::Term& term = termsOf(spec_, variable_)[size_t(term_)];
    const auto params = term.parameters();
    if (type_->text() == QString::fromLatin1(term.typeName()) && params.size() == boxes_.size() &&
        shown_term_ == term_ && shown_variable_ == variable_) {
      for (size_t i = 0; i < params.size(); ++i) {
        const QSignalBlocker block(boxes_[i]);
        boxes_[i]->setValue(params[i]);
      }
      if (const auto* f = std::get_if<fz::Function>(&term.shape); f && formula_) {
        formula_->setText(QString::fromStdString(f->formula.text()));
      }
      return;
    }
  }
  shown_term_ = term_;
  shown_variable_ = variable_;
  while (form_->rowCount() > 0) form_->removeRow(0);
  boxes_.clear();
  formula_ = nullptr;
  if (variable_ < 0 || term_ < 0 || term_ >= static_cast<int>(termsOf(spec_, variable_).size())) {
    type_->clear();
    return;
  }
  const fz::Term& term = termsOf(spec_, variable_)[size_t(term_)];
  type_->setText(QString::fromLatin1(term.typeName()));
  const auto params = term.parameters();
  const auto names = parameterNames(term);
  const auto info = term.parameterInfo();
  auto* row = new QWidget(this);
  auto* line = new QHBoxLayout(row);
  line->setContentsMargins(0, 0, 0, 0);
  const double span = variableMaximum(spec_, variable_) - variableMinimum(spec_, variable_);
  for (size_t i = 0; i < params.size(); ++i) {
    auto* box = new QDoubleSpinBox(row);
    setParameterRange(box, info[i].kind, variableMinimum(spec_, variable_),
                      variableMaximum(spec_, variable_));
    using Kind = fz::TermParameter::Kind;
    box->setDecimals(span >= 20 ? 2 : 3);
    box->setSingleStep(info[i].kind == Kind::Height ? 0.05 : span / 100.0);
    box->setKeyboardTracking(false);
    box->setValue(params[i]);
    box->setAccessibleName(names[i]);
    line->addWidget(new QLabel(names[i], row));
    line->addWidget(box, 1);
    connect(box, &QDoubleSpinBox::valueChanged, this,
            [this, i](double value) { parameterTyped(static_cast<int>(i), value); });
    boxes_.push_back(box);
  }
  form_->addRow(tr("Parameters"), row);
  if (const auto* f = std::get_if<fz::Function>(&term.shape)) {
    // A formula is not a list of numbers: its text, checked when the operator leaves the field.
    formula_ = new QLineEdit(QString::fromStdString(f->formula.text()), this);
    formula_->setAccessibleName(tr("Formula"));
    connect(formula_, &QLineEdit::editingFinished, this,
            [this] { formulaTyped(formula_->text()); });
    form_->addRow(tr("Formula"), formula_);
  }
}

void MembershipEditor::pushEdit(const fz::EngineSpec& after, const QString& text, int merge_key) {
  if (sameSpec(after, spec_)) return;
  if (state_ == ApplyState::Applied || state_ == ApplyState::Refused) state_ = ApplyState::Idle;
  undo_.push(new SpecEditCommand(
      spec_, after, text, [this](const fz::EngineSpec& s) { setSpec(s); }, merge_key));
}

void MembershipEditor::parameterTyped(int parameter, double value) {
  if (variable_ < 0 || term_ < 0) return;
  fz::EngineSpec after = spec_;
  fz::Term& term = termsOf(after, variable_)[size_t(term_)];
  auto params = term.parameters();
  params[size_t(parameter)] = value;
  term = withParameters(term, params);
  const int key = (variable_ * 64 + term_) * 16 + parameter;
  pushEdit(after,
           tr("%1 %2 = %3")
               .arg(QString::fromStdString(term.name), parameterNames(term)[size_t(parameter)])
               .arg(value),
           key);
}

void MembershipEditor::formulaTyped(const QString& text) {
  if (variable_ < 0 || term_ < 0) return;
  fz::EngineSpec after = spec_;
  fz::Term& term = termsOf(after, variable_)[size_t(term_)];
  int column = 0;
  auto made = fz::makeFunctionTerm(term.name, text.toStdString(), &column);
  if (!made) {
    setStatus(ApplyState::Refused,
              tr("<span style='color:#b00'>Formula not changed: %1 (column %2)</span>")
                  .arg(QString::fromStdString(made.message()).toHtmlEscaped())
                  .arg(column));
    return;
  }
  made->line = term.line;
  term = std::move(*made);
  pushEdit(after, tr("%1 = %2").arg(QString::fromStdString(term.name), text));
}

void MembershipEditor::termDragged(int t, const std::vector<double>& params) {
  // Live: the preview follows the drag; the undo step is made on release.
  fz::EngineSpec live = spec_;
  fz::Term& term = termsOf(live, variable_)[size_t(t)];
  term = withParameters(term, params);
  for (size_t i = 0; i < boxes_.size() && i < params.size(); ++i) {
    const QSignalBlocker block(boxes_[i]);
    boxes_[i]->setValue(params[i]);
  }
  updatePreview(live);
}

void MembershipEditor::termDropped(int t, const std::vector<double>&,
                                   const std::vector<double>& after) {
  fz::EngineSpec edited = spec_;
  fz::Term& term = termsOf(edited, variable_)[size_t(t)];
  term = withParameters(term, after);
  pushEdit(edited, tr("drag a vertex of %1").arg(QString::fromStdString(term.name)));
}

void MembershipEditor::refresh() {
  if (variable_ >= 0 && variable_ < variableCount(spec_)) {
    plot_->setTerms(termsOf(spec_, variable_));
    // The robot's shapes, dashed, beside the edited ones.
    const bool comparable = variable_ < variableCount(robot_spec_) &&
                            variableName(robot_spec_, variable_) == variableName(spec_, variable_);
    plot_->setReferenceTerms(comparable ? termsOf(robot_spec_, variable_)
                                        : std::vector<fz::Term>{});
  }
  rebuildParameterBoxes();
  updatePreview(spec_);
  const auto problems = fz::Engine::check(spec_, liveEditOptions());
  problems_ = QString::fromStdString(fz::joinDiagnostics(problems));
  apply_->setEnabled(modified() && problems.empty() && state_ != ApplyState::Pending &&
                     robot_version_ >= 0);
  revert_->setEnabled(modified());
  if (!problems.empty())
    status_label_->setText(
        tr("<span style='color:#b00'>Cannot apply: %1</span>").arg(problems_.toHtmlEscaped()));
  else
    status_label_->setText(status_text_);
}

std::optional<double> MembershipEditor::evaluate(const fz::EngineSpec& spec,
                                                 QString* problem) const {
  auto engine = fz::Engine::build(spec);
  if (!engine.ok()) {
    if (problem) *problem = QString::fromStdString(engine.message());
    return std::nullopt;
  }
  std::vector<double> in;
  for (const auto& v : spec.inputs) {
    const auto it = std::find_if(inputs_.begin(), inputs_.end(),
                                 [&](const auto& p) { return p.first == v.name; });
    if (it == inputs_.end()) {
      if (problem)
        *problem = tr("the person has no value for %1").arg(QString::fromStdString(v.name));
      return std::nullopt;
    }
    in.push_back(it->second);
  }
  if (spec.outputs.empty()) return std::nullopt;
  std::vector<double> out(spec.outputs.size());
  fz::Workspace ws(*engine);
  engine->evaluate(in, out, ws);
  return out.front();
}

void MembershipEditor::updatePreview(const fz::EngineSpec& spec) {
  preview_.reset();
  if (person_ < 0 || inputs_.empty()) {
    preview_label_->setText(
        tr("Select a confirmed person to preview the edit on their current inputs."));
    return;
  }
  QString problem;
  const auto robot = evaluate(robot_spec_, nullptr);
  preview_ = evaluate(spec, &problem);
  QStringList values;
  for (const auto& [name, value] : inputs_)
    values << QStringLiteral("%1 %2").arg(QString::fromStdString(name)).arg(value, 0, 'g', 3);
  QString text = tr("Person #%1 (%2): ").arg(person_).arg(values.join(QStringLiteral(", ")));
  if (!preview_) {
    preview_label_->setText(text + tr("no preview: %1").arg(problem));
    return;
  }
  if (robot)
    text += tr("interest on the robot's system %1 → with these edits <b>%2</b> (%3)")
                .arg(*robot, 0, 'f', 3)
                .arg(*preview_, 0, 'f', 3)
                .arg(signedNumber(*preview_ - *robot));
  else
    text += tr("interest with these edits <b>%1</b>").arg(*preview_, 0, 'f', 3);
  preview_label_->setText(text);
}

void MembershipEditor::setPersonInputs(const core::InterestReport& report) {
  person_ = report.track_id;
  inputs_.clear();
  for (const auto& in : report.trace.inputs) inputs_.emplace_back(in.variable, in.value);
  if (inputs_.empty())  // a report without a trace: the interest estimator's three inputs
    inputs_ = {{"Distance", report.distance},
               {"Angle", report.angle_deg},
               {"Attention", report.attention}};
  robot_interest_ = report.interest;
  showTerm(variable_, term_);  // the input line on the shown variable
  updatePreview(spec_);
}

void MembershipEditor::clearPersonInputs() {
  person_ = -1;
  inputs_.clear();
  plot_->setInput(std::nullopt);
  updatePreview(spec_);
}

void MembershipEditor::setStatus(ApplyState state, const QString& text) {
  state_ = state;
  status_text_ = text;
  refresh();
}

void MembershipEditor::apply() {
  if (!modified() || robot_version_ < 0) return;
  // The robot knows the system by its own name, whatever an imported file calls itself.
  const std::string system = robot_spec_.name.empty() ? spec_.name : robot_spec_.name;
  if (sameStructure(robot_spec_, spec_)) {
    const auto changes = changedTerms(robot_spec_, spec_);
    QStringList names;
    for (const auto& c : changes)
      names << QStringLiteral("%1.%2").arg(QString::fromStdString(c.variable),
                                           QString::fromStdString(c.term));
    pending_ = static_cast<int>(changes.size());
    setStatus(ApplyState::Pending,
              tr("Pending: %1 sent to the robot…").arg(names.join(QStringLiteral(", "))));
    for (const auto& c : changes)
      emit applyRequested(net::SetTerm{system, c.variable, c.term, c.parameters, c.formula});
    return;
  }
  pending_ = 1;
  setStatus(ApplyState::Pending, tr("Pending: the whole system sent to the robot…"));
  emit applySystemRequested(net::SetFuzzySystem{system, fz::exportFll(spec_)});
}

void MembershipEditor::onApplied(int version) {
  if (state_ != ApplyState::Pending) return;
  if (--pending_ > 0) return;
  robot_spec_ = spec_;  // the robot now runs what was sent
  robot_version_ = version;
  setStatus(ApplyState::Applied,
            tr("<span style='color:#070'>Applied: the robot runs version %1</span>").arg(version));
  updatePreview(spec_);
}

void MembershipEditor::onRefused(const QString& reason) {
  pending_ = 0;
  setStatus(ApplyState::Refused,
            tr("<span style='color:#b00'>Refused by the robot: %1</span> — your edits are kept")
                .arg(reason.toHtmlEscaped()));
}

void MembershipEditor::revertToRobot() {
  pushEdit(robot_spec_, tr("revert to the robot's system"));
}

bool MembershipEditor::importFll(const QString& text) {
  auto parsed = fz::importFll(text.toStdString());
  if (!parsed.ok()) {
    setStatus(ApplyState::Refused,
              tr("<span style='color:#b00'>The FLL does not read: %1</span>")
                  .arg(QString::fromStdString(parsed.message()).toHtmlEscaped()));
    return false;
  }
  pushEdit(parsed->spec(), tr("import FLL"));
  return true;
}

QString MembershipEditor::exportFll() const { return QString::fromStdString(fz::exportFll(spec_)); }

void MembershipEditor::openFll() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Import FLL"), {},
                                                    tr("fuzzylite (*.fll);;All files (*)"));
  if (path.isEmpty()) return;
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) {
    setStatus(state_, tr("Cannot read %1: %2").arg(path, f.errorString()));
    return;
  }
  importFll(QString::fromUtf8(f.readAll()));
}

void MembershipEditor::saveFll() {
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export FLL"), QString::fromStdString(spec_.name) + ".fll", tr("fuzzylite (*.fll)"));
  if (path.isEmpty()) return;
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Text) || f.write(exportFll().toUtf8()) < 0)
    setStatus(state_, tr("Cannot write %1: %2").arg(path, f.errorString()));
}

}  // namespace heed::widgets
