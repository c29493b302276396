// The inspector shows the selected person's reasoning from a real interest.fll evaluation:
// inputs on their membership functions, every rule's firing strength, the output set and
// its centroid, and the interest history.
#include <QtTest>

#include <QHeaderView>
#include <QLineSeries>
#include <QSortFilterProxyModel>
#include <QTableView>

#include "core/interest/interest_estimator.h"
#include "support/resources.h"
#include "widgets/fuzzy_inspector.h"
#include "widgets/interest_history_chart.h"
#include "widgets/membership_plot.h"
#include "widgets/output_set_plot.h"
#include "widgets/rule_table_model.h"

using namespace heed::widgets;
using namespace heed::core;

class TestFuzzyInspector : public QObject {
  Q_OBJECT
  std::optional<InterestEstimator> estimator_;

  InterestReport report(int id, double x, double y, double attention) {
    InterestReport r = estimator_->evaluateOne(x, y, attention);
    r.track_id = id;
    return r;
  }

 private slots:
  void initTestCase() {
    auto e = InterestEstimator::fromFile(heed::test::interestFll());
    QVERIFY2(e.ok(), e.ok() ? "" : e.message().c_str());
    estimator_.emplace(std::move(e).value());
  }

  void selectedPerson_showsInputsRulesAndCentroid() {
    FuzzyInspector view;
    view.resize(1000, 700);
    view.setSystem(estimator_->system().snapshot()->spec());
    const InterestReport near = report(3, 1.2, 0.1, 0.9);
    view.setReports(10.0, {near, report(4, 4.0, -2.0, 0.1)});
    view.selectPerson(3);
    QCOMPARE(view.inputPlots().size(), size_t(3));
    QVERIFY2(view.summary().contains(QStringLiteral("#3")), qPrintable(view.summary()));
    QVERIFY(view.summary().contains(QString::number(near.interest, 'f', 3)));
    // Every rule listed, strongest first, the count of firing rules stated.
    QCOMPARE(view.rules()->ruleCount(), 27);
    int firing = 0;
    double strongest = 0;
    for (const auto& r : near.trace.rules)
      firing += r.firing > 0, strongest = std::max(strongest, r.firing);
    QCOMPARE(view.rules()->activeRules(), firing);
    const QModelIndex top = view.ruleTable()->model()->index(0, RuleTableModel::Firing);
    QCOMPARE(top.data(Qt::UserRole).toDouble(), strongest);
    QCOMPARE(view.outputPlot()->centroid(), near.interest);
  }

  // At the width the Tuning layout gives the inspector (600 px), every rule cell and header is
  // shown whole: no term elided to "…".
  void ruleTable_atTuningWidth_showsEveryTermWhole() {
    FuzzyInspector view;
    view.resize(600, 640);
    view.setSystem(estimator_->system().snapshot()->spec());
    view.setReports(10.0, {report(3, 1.2, 0.1, 0.9)});
    view.selectPerson(3);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QTableView* t = view.ruleTable();
    const QAbstractItemModel* m = t->model();
    QVERIFY(m->columnCount() > RuleTableModel::FirstRuleColumn + 1);  // one column per variable
    const QFontMetrics fm(t->font());
    for (int c = RuleTableModel::FirstRuleColumn; c < m->columnCount(); ++c) {
      int widest = t->horizontalHeader()->fontMetrics().horizontalAdvance(
          m->headerData(c, Qt::Horizontal).toString());
      for (int r = 0; r < m->rowCount(); ++r)
        widest = std::max(widest, fm.horizontalAdvance(m->index(r, c).data().toString()));
      QVERIFY2(t->columnWidth(c) >= widest + 4,
               qPrintable(QString("column %1 (%2) is %3 px, its widest text %4 px")
                              .arg(c)
                              .arg(m->headerData(c, Qt::Horizontal).toString())
                              .arg(t->columnWidth(c))
                              .arg(widest)));
    }
    QVERIFY(t->columnWidth(RuleTableModel::Firing) >= fm.horizontalAdvance("0.000") + 8);
  }

  void centroidLine_isDrawnAtTheCrispValue() {
    FuzzyInspector view;
    view.resize(1000, 700);
    view.setSystem(estimator_->system().snapshot()->spec());
    const InterestReport r = report(1, 1.0, 0.0, 0.95);
    view.setReports(1.0, {r});
    view.selectPerson(1);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    OutputSetPlot* out = view.outputPlot();
    const QImage img = out->grab().toImage();
    const QPointF at = out->toWidget(r.interest, 0.5);
    bool red = false;
    for (int dx = -1; dx <= 1; ++dx) {
      const QColor c(img.pixel(static_cast<int>(at.x()) + dx, static_cast<int>(at.y())));
      red = red || (c.red() > 150 && c.green() < 80 && c.blue() < 80);
    }
    QVERIFY(red);
  }

  void inputLine_marksTheInputValue() {
    FuzzyInspector view;
    view.resize(1000, 700);
    view.setSystem(estimator_->system().snapshot()->spec());
    view.setReports(1.0, {report(1, 2.0, 0.0, 0.5)});
    view.selectPerson(1);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    MembershipPlot* distance = view.inputPlots()[0];
    const QImage img = distance->grab().toImage();
    const QPointF at = distance->toWidget(2.0, 0.25);  // the dashed line's first dash
    bool red = false;
    for (int dy = -2; dy <= 2 && !red; ++dy) {
      const QColor c(
          img.pixel(static_cast<int>(std::lround(at.x())), static_cast<int>(at.y()) + dy));
      red = c.red() > 150 && c.green() < 90 && c.blue() < 90;
    }
    QVERIFY(red);
  }

  void termNames_narrowPlot_neverPrintOverEachOther() {
    // A plot as narrow as the inspector gets beside the camera (230 px): each input's term
    // names with their degrees ("Low 1.00", "Medium 0.00") are placed whole, inside the
    // widget, and no two overlap.
    const auto spec = estimator_->system().snapshot()->spec();
    for (const auto& in : spec.inputs)
      for (const double at : {in.minimum, (in.minimum + in.maximum) / 2, in.maximum}) {
        MembershipPlot plot;
        plot.setVariable(QString::fromStdString(in.name), in.minimum, in.maximum, in.terms);
        plot.setInput(at);
        plot.resize(230, 150);
        const std::vector<QRectF> labels = plot.termLabelRects();
        QCOMPARE(labels.size(), in.terms.size());
        const QFontMetrics fm(plot.font());
        for (size_t i = 0; i < labels.size(); ++i) {
          const QString where = QStringLiteral("%1 at %2, term %3")
                                    .arg(QString::fromStdString(in.name))
                                    .arg(at)
                                    .arg(plot.termLabel(int(i)));
          QVERIFY2(labels[i].width() >= fm.horizontalAdvance(plot.termLabel(int(i))),
                   qPrintable(where));
          QVERIFY2(QRectF(plot.rect()).contains(labels[i]), qPrintable(where));
          for (size_t j = 0; j < i; ++j)
            QVERIFY2(!labels[i].intersects(labels[j]),
                     qPrintable(where + " overlaps " + plot.termLabel(int(j))));
        }
      }
  }

  void outputLabels_narrowPlot_neverPrintOverEachOther() {
    // The output plot at the same width: the clipped terms' names with their degrees
    // ("Medium 0.15", "High 0.29") and the centroid's value, for people near and far,
    // looking and not, are placed whole inside the widget and clear of each other.
    const auto spec = estimator_->system().snapshot()->spec();
    int clipped_seen = 0;
    for (const double x : {0.8, 1.5, 2.5, 4.0})
      for (const double attention : {0.1, 0.5, 0.9}) {
        OutputSetPlot plot;
        plot.setVariable(spec.outputs.front());
        plot.setTrace(report(1, x, 0.3, attention).trace.outputs.front());
        plot.resize(230, 150);
        std::vector<QRectF> labels = plot.clipLabelRects();
        std::vector<QString> texts;
        for (size_t i = 0; i < labels.size(); ++i) texts.push_back(plot.clipLabel(int(i)));
        labels.push_back(plot.centroidLabelRect());
        texts.push_back(QStringLiteral("centroid"));
        QVERIFY(!labels.back().isNull());
        for (size_t i = 0; i < labels.size(); ++i) {
          if (texts[i].isEmpty()) {
            QVERIFY(labels[i].isNull());
            continue;
          }
          clipped_seen += i + 1 < labels.size();
          const QString where =
              QStringLiteral("x %1, attention %2, %3").arg(x).arg(attention).arg(texts[i]);
          QVERIFY2(QRectF(plot.rect()).contains(labels[i]), qPrintable(where));
          for (size_t j = 0; j < i; ++j)
            QVERIFY2(texts[j].isEmpty() || !labels[i].intersects(labels[j]),
                     qPrintable(where + " overlaps " + texts[j]));
        }
      }
    QVERIFY(clipped_seen >= 24);  // at least two clipped terms per case on average
  }

  void conjunctiveRules_getOneColumnPerVariable() {
    ConjunctiveRule r;
    QVERIFY(parseConjunctive(
        "if Attention is High and Distance is very Low then Interest is VeryHigh", r));
    QCOMPARE(r.antecedent.size(), size_t(2));
    QCOMPARE(r.antecedent[1].second, std::string("very Low"));
    QCOMPARE(r.consequent.second, std::string("VeryHigh"));
    QVERIFY(!parseConjunctive("if A is X or B is Y then C is Z", r));
    QVERIFY(!parseConjunctive("if A is X then C is Z with 0.5", r));
    RuleTableModel model;
    model.setRules(report(1, 1.0, 0.0, 0.9).trace.rules);
    QVERIFY(model.splitIntoVariables());
    QCOMPARE(model.columnCount(), RuleTableModel::FirstRuleColumn + 4);
    QCOMPARE(model.headerData(RuleTableModel::FirstRuleColumn + 3, Qt::Horizontal).toString(),
             QStringLiteral("→ Interest"));
    // interest.fll's rule 2: High attention, Low distance, Center → VeryHigh.
    QCOMPARE(model.index(1, RuleTableModel::FirstRuleColumn + 1).data().toString(),
             QStringLiteral("Low"));
    QCOMPARE(model.index(1, RuleTableModel::FirstRuleColumn + 3).data().toString(),
             QStringLiteral("VeryHigh"));
    model.setRules({{"if A is X or B is Y then C is Z", 0.5}});
    QVERIFY(!model.splitIntoVariables());
    QCOMPARE(model.index(0, RuleTableModel::FirstRuleColumn).data().toString(),
             QStringLiteral("if A is X or B is Y then C is Z"));
  }

  void unconfirmedPerson_saysSo() {
    FuzzyInspector view;
    view.setSystem(estimator_->system().snapshot()->spec());
    view.setReports(1.0, {report(1, 2.0, 0.0, 0.5)});
    view.selectPerson(9);
    QVERIFY2(view.summary().contains(QStringLiteral("not a confirmed person")),
             qPrintable(view.summary()));
    QCOMPARE(view.rules()->ruleCount(), 0);
  }

  void history_keepsOneSeriesPerPersonWithinTheWindow() {
    InterestHistoryChart chart;
    chart.setWindow(10);
    for (int i = 0; i <= 30; ++i) {
      chart.addSample(1, i, 0.5);
      if (i < 5) chart.addSample(2, i, 0.2);
    }
    QCOMPARE(chart.seriesCount(), 1);  // #2's samples all left the window
    QCOMPARE(chart.series(1)->count(), 11);
    QCOMPARE(chart.series(1)->at(0).x(), 20.0);
  }
};

QTEST_MAIN(TestFuzzyInspector)
#include "tst_fuzzy_inspector.moc"
