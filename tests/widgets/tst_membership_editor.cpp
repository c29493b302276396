// Editing membership functions: dragging a vertex changes the term and cannot pass its
// neighbours; Apply sends the new parameters as SetTerm; the robot's answer (applied with a
// version, or refused with a reason) is shown; undo, revert, FLL import and the preview work.
#include <QtTest>

#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>

#include "core/fuzzy/fll/fll_importer.h"
#include "core/interest/interest_estimator.h"
#include "support/every_term_fll.h"
#include "support/resources.h"
#include "widgets/membership_editor.h"
#include "widgets/membership_plot.h"
#include "widgets/term_vertices.h"

using namespace heed::widgets;
using namespace heed::core;
namespace fz = heed::core::fuzzy;

Q_DECLARE_METATYPE(heed::net::SetTerm)
Q_DECLARE_METATYPE(heed::net::SetFuzzySystem)

namespace {
QString interestFll() {
  auto text = fz::readTextFile(heed::test::interestFll());
  return text.ok() ? QString::fromStdString(text.value()) : QString();
}

std::vector<double> params(const MembershipEditor& e, const char* variable, const char* term) {
  const fz::EngineSpec& s = e.workingSpec();
  for (const auto& v : s.inputs)
    if (v.name == variable)
      for (const auto& t : v.terms)
        if (t.name == term) return t.parameters();
  return {};
}

// Drags the handle of vertex `vertex` of the selected term to value x (at its own degree).
void drag(MembershipPlot* plot, int vertex, double x) {
  const QPoint from = plot->handlePositions(plot->selectedTerm())[size_t(vertex)].toPoint();
  const QPoint to(static_cast<int>(std::lround(plot->toWidget(x, 0).x())), from.y());
  QTest::mousePress(plot, Qt::LeftButton, {}, from);
  QTest::mouseMove(plot, (from + to) / 2);
  QTest::mouseMove(plot, to);
  QTest::mouseRelease(plot, Qt::LeftButton, {}, to);
}
}  // namespace

class TestMembershipEditor : public QObject {
  Q_OBJECT
  QString fll_;

  void setUp(MembershipEditor& e) {
    e.resize(800, 600);
    e.setRobotSystem(fll_, 4);
    e.show();
    QVERIFY(QTest::qWaitForWindowExposed(&e));
    QVERIFY(
        e.selectTerm(QStringLiteral("Distance"), QStringLiteral("Medium")));  // Triangle 1 2 3.5
  }

 private slots:
  void initTestCase() {
    qRegisterMetaType<heed::net::SetTerm>();
    qRegisterMetaType<heed::net::SetFuzzySystem>();
    fll_ = interestFll();
    QVERIFY(!fll_.isEmpty());
  }

  void moveVertex_staysBetweenItsNeighbours() {
    const fz::Term tri = withParameters(fz::Term{"T", fz::Triangle{}}, {1, 2, 3.5});
    QCOMPARE(moveVertex(tri, 1, 2.5, 0, 6), (std::vector<double>{1, 2.5, 3.5}));
    QCOMPARE(moveVertex(tri, 1, 5.0, 0, 6), (std::vector<double>{1, 3.5, 3.5}));
    QCOMPARE(moveVertex(tri, 0, -2.0, 0, 6), (std::vector<double>{0, 2, 3.5}));  // range
    const fz::Term falling = withParameters(fz::Term{"R", fz::Ramp{}}, {0.8, 0.2});
    QCOMPARE(moveVertex(falling, 1, 0.9, 0, 1), (std::vector<double>{0.8, 0.8}));  // keeps falling
    const fz::Term gauss = withParameters(fz::Term{"G", fz::Gaussian{}}, {0.5, 0.1});
    QVERIFY(termVertices(gauss).empty());
  }

  void dragVertex_changesTheTerm_andApplySendsIt() {
    MembershipEditor e;
    setUp(e);
    MembershipPlot* plot = e.plot();
    drag(plot, 1, 2.5);  // the peak b: 2 → 2.5
    const auto p = params(e, "Distance", "Medium");
    QCOMPARE(p.size(), size_t(3));
    QVERIFY2(std::abs(p[1] - 2.5) < 0.03, qPrintable(QString::number(p[1])));
    QCOMPARE(std::round(p[1] * 100) / 100, p[1]);  // on the 0.01 step of a 6 m range
    QCOMPARE(p[0], 1.0);
    QCOMPARE(p[2], 3.5);
    QVERIFY(e.modified());
    QCOMPARE(e.parameterBoxes()[1]->value(), p[1]);  // the typed view follows the drag

    QSignalSpy spy(&e, &MembershipEditor::applyRequested);
    QVERIFY(e.applyButton()->isEnabled());
    QTest::mouseClick(e.applyButton(), Qt::LeftButton);
    QCOMPARE(spy.count(), 1);
    const auto edit = spy.takeFirst().at(0).value<heed::net::SetTerm>();
    QCOMPARE(edit.system, std::string("interest"));
    QCOMPARE(edit.variable, std::string("Distance"));
    QCOMPARE(edit.term, std::string("Medium"));
    QCOMPARE(edit.parameters, p);
    QVERIFY(e.applyState() == MembershipEditor::ApplyState::Pending);
    QVERIFY2(e.statusText().contains(QStringLiteral("Pending")), qPrintable(e.statusText()));
    e.onApplied(5);
    QVERIFY(e.applyState() == MembershipEditor::ApplyState::Applied);
    QVERIFY2(e.statusText().contains(QStringLiteral("version 5")), qPrintable(e.statusText()));
    QVERIFY(!e.modified());
  }

  void dragPastANeighbour_stopsAtIt() {
    MembershipEditor e;
    setUp(e);
    drag(e.plot(), 1, 5.5);  // the peak towards and past c = 3.5
    const auto p = params(e, "Distance", "Medium");
    QCOMPARE(p[1], 3.5);
    QCOMPARE(p[2], 3.5);
    drag(e.plot(), 0, 4.5);  // a cannot pass b either
    QCOMPARE(params(e, "Distance", "Medium")[0], 3.5);
  }

  void refusal_isShownWithTheRobotsReason() {
    MembershipEditor e;
    setUp(e);
    drag(e.plot(), 2, 3.0);
    e.apply();
    e.onRefused(QStringLiteral("Distance/Medium: c must lie inside [0, 6]"));
    QVERIFY(e.applyState() == MembershipEditor::ApplyState::Refused);
    QVERIFY2(e.statusText().contains(QStringLiteral("c must lie inside [0, 6]")),
             qPrintable(e.statusText()));
    QVERIFY(e.modified());  // the edit is kept to fix and try again
  }

  void undoRedoAndRevert_restoreParameters() {
    MembershipEditor e;
    setUp(e);
    drag(e.plot(), 1, 2.5);
    const double edited = params(e, "Distance", "Medium")[1];
    e.undoStack()->undo();
    QCOMPARE(params(e, "Distance", "Medium")[1], 2.0);
    e.undoStack()->redo();
    QCOMPARE(params(e, "Distance", "Medium")[1], edited);
    e.revertToRobot();
    QCOMPARE(params(e, "Distance", "Medium")[1], 2.0);
    QVERIFY(!e.modified());
  }

  void typedParameter_isOneUndoStep_andInvalidOrderBlocksApply() {
    MembershipEditor e;
    setUp(e);
    e.parameterBoxes()[0]->setValue(1.5);
    QCOMPARE(params(e, "Distance", "Medium")[0], 1.5);
    QVERIFY(e.applyButton()->isEnabled());
    e.parameterBoxes()[0]->setValue(3.0);  // a > b = 2: refused locally before it is sent
    QVERIFY(!e.applyButton()->isEnabled());
    QVERIFY2(e.statusText().contains(QStringLiteral("Cannot apply")), qPrintable(e.statusText()));
    QCOMPARE(e.undoStack()->count(), 1);  // the typed values merged
  }

  void preview_evaluatesTheEditOnThePersonsInputs() {
    MembershipEditor e;
    setUp(e);
    auto est = InterestEstimator::fromText(fll_.toStdString());
    QVERIFY(est.ok());
    InterestReport r = est->evaluateOne(1.5, 0.0, 0.9);  // Distance 1.5: half Low, half Medium
    r.track_id = 6;
    e.setPersonInputs(r);
    QVERIFY(e.previewInterest().has_value());
    QVERIFY(std::abs(*e.previewInterest() - r.interest) < 1e-9);
    QVERIFY2(e.previewText().contains(QStringLiteral("#6")), qPrintable(e.previewText()));
    drag(e.plot(), 1, 3.0);  // Medium's peak moves away: 1.5 m is less Medium
    QVERIFY(std::abs(*e.previewInterest() - r.interest) > 1e-3);
  }

  void everyTermType_editedByItsParameters_withinTheirRanges() {
    // Piecewise-linear terms keep their draggable vertices; every other type gets one box per
    // parameter, named as FLL names it, with a range for its kind; a Function shows its formula.
    MembershipEditor e;
    e.resize(820, 560);
    e.setRobotSystem(QString::fromLatin1(heed::test::kEveryTermFll), 1);
    e.show();
    QVERIFY(QTest::qWaitForWindowExposed(&e));
    const fz::EngineSpec spec = e.workingSpec();
    int kinds = 0;
    auto checkTerms = [&](const std::string& variable, const std::vector<fz::Term>& terms) {
      for (const fz::Term& t : terms) {
        QVERIFY2(e.selectTerm(QString::fromStdString(variable), QString::fromStdString(t.name)),
                 t.name.c_str());
        QCoreApplication::processEvents();
        const auto boxes = e.findChildren<QDoubleSpinBox*>();
        const auto p = t.parameters();
        const auto info = t.parameterInfo();
        QCOMPARE(static_cast<size_t>(boxes.size()), p.size());
        for (size_t i = 0; i < p.size(); ++i) {
          QCOMPARE(boxes[int(i)]->accessibleName(), QString::fromStdString(info[i].name));
          QVERIFY2(p[i] >= boxes[int(i)]->minimum() && p[i] <= boxes[int(i)]->maximum(),
                   qPrintable(QString("%1 %2 = %3 outside its box")
                                  .arg(t.typeName())
                                  .arg(info[i].name.c_str())
                                  .arg(p[i])));
          QCOMPARE(boxes[int(i)]->value(), p[i]);
        }
        const bool formula = std::holds_alternative<fz::Function>(t.shape);
        bool shown = false;
        for (auto* l : e.findChildren<QLineEdit*>())
          shown = shown || (formula && l->text() == QString::fromStdString(t.parameterText()));
        QCOMPARE(shown, formula);
        QVERIFY(!e.grab().isNull());  // paints every type without failing
        ++kinds;
      }
    };
    checkTerms("x", spec.inputs[0].terms);
    checkTerms("sugeno", spec.outputs[1].terms);
    QCOMPARE(kinds, 23);
    // Typing a Bell's slope edits it like any other parameter.
    QVERIFY(e.selectTerm(QStringLiteral("x"), QStringLiteral("M")));
    auto boxes = e.findChildren<QDoubleSpinBox*>();
    boxes[2]->setValue(2.0);
    QCOMPARE(params(e, "x", "M")[2], 2.0);
  }

  void functionFormula_typed_appliedAsSetTermFormula_badOneRefusedWithColumn() {
    MembershipEditor e;
    e.setRobotSystem(QString::fromLatin1(heed::test::kEveryTermFll), 1);
    QVERIFY(e.selectTerm(QStringLiteral("x"), QStringLiteral("T")));
    auto* field = e.findChild<QLineEdit*>();
    QVERIFY(field);
    // A formula that does not parse: refused here, with where; the working system unchanged.
    field->setText(QStringLiteral("exp(-((x - 5) / 0.3)^"));
    emit field->editingFinished();
    QVERIFY2(e.statusText().contains(QStringLiteral("Formula not changed")) &&
                 e.statusText().contains(QStringLiteral("column")),
             qPrintable(e.statusText()));
    QVERIFY(!e.modified());
    // A good one: the working term changes and Apply sends it as the SetTerm's formula.
    field = e.findChild<QLineEdit*>();
    field->setText(QStringLiteral("exp(-((x - 5) / 0.3)^2)"));
    emit field->editingFinished();
    QVERIFY(e.modified());
    QSignalSpy spy(&e, &MembershipEditor::applyRequested);
    QVERIFY2(e.applyButton()->isEnabled(), qPrintable(e.statusText()));
    QTest::mouseClick(e.applyButton(), Qt::LeftButton);
    QCOMPARE(spy.count(), 1);
    const auto edit = spy.takeFirst().at(0).value<heed::net::SetTerm>();
    QCOMPARE(edit.variable, std::string("x"));
    QCOMPARE(edit.term, std::string("T"));
    QVERIFY(edit.parameters.empty());
    QCOMPARE(QString::fromStdString(edit.formula), QStringLiteral("exp(-((x - 5) / 0.3)^2)"));
  }

  void importFll_replacesTheWorkingCopyOrShowsProblems() {
    MembershipEditor e;
    setUp(e);
    QVERIFY(!e.importFll(QStringLiteral("Engine: x\nInputVariable: A\n  range: 1 0\n")));
    QVERIFY(!e.statusText().isEmpty());
    QString other = fll_;
    other.replace(QStringLiteral("term: Medium Triangle 1.000 2.000 3.500"),
                  QStringLiteral("term: Medium Triangle 1.000 2.500 3.500"));
    QVERIFY(e.importFll(other));
    QCOMPARE(params(e, "Distance", "Medium")[1], 2.5);
    QVERIFY(e.exportFll().contains(QStringLiteral("Medium Triangle 1.000 2.500 3.500")));
  }

  void importedSystemWithMoreChanges_isSentWhole_underTheRobotsName() {
    MembershipEditor e;
    setUp(e);
    QString other = fll_;
    other.replace(QStringLiteral("Engine: interest"), QStringLiteral("Engine: tuned"));
    other.replace(QStringLiteral("then Interest is VeryHigh"),
                  QStringLiteral("then Interest is High"));
    QVERIFY(e.importFll(other));
    QSignalSpy terms(&e, &MembershipEditor::applyRequested);
    QSignalSpy whole(&e, &MembershipEditor::applySystemRequested);
    e.apply();
    QCOMPARE(terms.count(), 0);
    QCOMPARE(whole.count(), 1);
    const auto sent = whole.takeFirst().at(0).value<heed::net::SetFuzzySystem>();
    QCOMPARE(sent.system, std::string("interest"));
    QVERIFY(QString::fromStdString(sent.fll).contains(QStringLiteral("Engine: tuned")));
    e.onApplied(9);
    QVERIFY(e.statusText().contains(QStringLiteral("version 9")));
  }
};

QTEST_MAIN(TestMembershipEditor)
#include "tst_membership_editor.moc"
