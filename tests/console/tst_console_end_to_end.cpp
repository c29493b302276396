// heed-console against a real heed-robot (simulator, real time) over tcp on 127.0.0.1, under
// the offscreen platform: within 5 s it shows a person, their interest and the rules that
// fire; Look For Person from its button reaches the robot; a membership edit applied in the
// editor changes the robot's interest reports; the E-stop button latches and releases;
// killing the robot shows "disconnected" and the console reconnects when it returns.
#include <QtTest>

#include <QDoubleSpinBox>
#include <QPushButton>

#include "../app/robot_process.h"
#include "app/console/console_bridge.h"
#include "app/console/main_window.h"
#include "widgets/fuzzy_inspector.h"
#include "widgets/membership_editor.h"
#include "widgets/people_model.h"
#include "widgets/rule_table_model.h"
#include "widgets/skills_panel.h"

using namespace heed;

class TestConsoleEndToEnd : public QObject {
  Q_OBJECT

  QProcess robot_;
  app::console::RobotEndpoints endpoints_;
  std::unique_ptr<app::console::ConsoleBridge> bridge_;
  std::unique_ptr<app::console::MainWindow> window_;

  bool startRobot(const QString& telemetry, const QString& commands) {
    const auto seen = test::startRobot(
        robot_, {"--sim", "interest", "--telemetry", telemetry, "--commands", commands});
    endpoints_.telemetry = seen.telemetry;
    endpoints_.commands = seen.commands;
    return !endpoints_.commands.isEmpty();
  }

 private slots:
  void initTestCase() {
    QVERIFY(startRobot("tcp://127.0.0.1:0", "tcp://127.0.0.1:0"));
    bridge_ = std::make_unique<app::console::ConsoleBridge>(endpoints_);
    window_ = std::make_unique<app::console::MainWindow>(*bridge_);
    window_->resize(1600, 1000);
    window_->show();
  }

  void connected_showsPersonInterestAndFiringRulesWithinFiveSeconds() {
    QTRY_VERIFY_WITH_TIMEOUT(window_->linkText().contains("connected to"), 5000);
    auto* people = window_->people();
    QTRY_VERIFY_WITH_TIMEOUT(people->rowCount() > 0, 5000);
    QTRY_VERIFY_WITH_TIMEOUT(
        [&] {
          for (int r = 0; r < people->rowCount(); ++r)
            if (people->data(people->index(r, widgets::PeopleModel::Interest), Qt::UserRole + 1)
                    .toDouble() > 0)
              return true;
          return false;
        }(),
        5000);
    QTRY_VERIFY_WITH_TIMEOUT(window_->inspector()->rules()->activeRules() > 0, 5000);
    // The shipped rule base: the paper's 27 rules, 18 of them for a person not approaching,
    // and 18 for one who approaches (resources/fuzzy/interest_approach.fll).
    QVERIFY(window_->inspector()->rules()->ruleCount() == 45);
  }

  void lookForPersonButton_reachesTheRobot() {
    auto* button = window_->skills()->skillButton("LookForPerson");
    QVERIFY(button && button->isEnabled());
    button->click();
    QTRY_VERIFY_WITH_TIMEOUT(window_->eventsText().contains("SkillStarted"), 10000);
    QTRY_VERIFY_WITH_TIMEOUT(window_->skills()->commandText("LookForPerson").contains("started"),
                             10000);
  }

  void membershipEdit_applied_changesTheRobotsInterest() {
    auto* editor = window_->editor();
    QTRY_VERIFY_WITH_TIMEOUT(editor->robotVersion() >= 0 && !editor->robotSpec().inputs.empty(),
                             10000);
    const int before = editor->robotVersion();
    QVERIFY(editor->selectTerm("Distance", "Low"));
    auto boxes = editor->parameterBoxes();
    QVERIFY(boxes.size() == 4);
    boxes[2]->setValue(1.4);  // the top of "Low" reaches 1.4 m instead of 1 m
    QVERIFY(editor->modified());
    editor->applyButton()->click();
    QTRY_COMPARE_WITH_TIMEOUT(editor->applyState(), widgets::MembershipEditor::ApplyState::Applied,
                              10000);
    QCOMPARE(editor->robotVersion(), before + 1);
    QTRY_VERIFY_WITH_TIMEOUT(
        [&] {
          const auto& p = window_->lastPerception();
          if (!p) return false;
          for (const auto& r : p->interest)
            if (r.system_version == static_cast<std::uint64_t>(before + 1)) return true;
          return false;
        }(),
        10000);
  }

  void membershipEdit_refusedByTheRobot_reasonShown() {
    auto* editor = window_->editor();
    // A SetTerm the robot refuses: a term the console does not know on its side.
    emit editor->applyRequested(net::SetTerm{"interest", "Distance", "NoSuchTerm", {0, 1, 2}});
    QTRY_COMPARE_WITH_TIMEOUT(editor->applyState(), widgets::MembershipEditor::ApplyState::Refused,
                              10000);
    QVERIFY2(editor->statusText().contains("NoSuchTerm"), qPrintable(editor->statusText()));
  }

  void emergencyStopButton_latchesAndReleases() {
    auto* estop = window_->skills()->emergencyButton();
    estop->click();
    QTRY_VERIFY_WITH_TIMEOUT(window_->lastState() && window_->lastState()->emergency_stop, 10000);
    estop->click();
    QTRY_VERIFY_WITH_TIMEOUT(window_->lastState() && !window_->lastState()->emergency_stop, 10000);
  }

  void robotKilled_showsDisconnected_thenReconnects() {
    const auto ep = endpoints_;
    robot_.kill();
    QVERIFY(robot_.waitForFinished(10000));
    QTRY_VERIFY_WITH_TIMEOUT(window_->linkText().contains("disconnected"), 15000);
    QVERIFY(startRobot(ep.telemetry, ep.commands));
    QCOMPARE(endpoints_.commands, ep.commands);
    QTRY_VERIFY_WITH_TIMEOUT(window_->linkText().contains("connected to"), 20000);
    QTRY_VERIFY_WITH_TIMEOUT(window_->people()->rowCount() > 0, 20000);
  }

  void cleanupTestCase() {
    window_.reset();
    bridge_.reset();
    robot_.terminate();
    robot_.waitForFinished(10000);
  }
};

QTEST_MAIN(TestConsoleEndToEnd)
#include "tst_console_end_to_end.moc"
