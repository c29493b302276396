// The skills panel: buttons disabled while the link is down (never the emergency stop), Look
// For Person sends its defaults, person skills carry the selected track, command states show.
#include <QtTest>

#include <QLineEdit>
#include <QPushButton>
#include <QShortcut>
#include <QSignalSpy>

#include "widgets/skills_panel.h"

using namespace heed::widgets;

using Params = QMap<QString, QString>;
Q_DECLARE_METATYPE(Params)

class TestSkillsPanel : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { qRegisterMetaType<Params>(); }

  void linkDown_disablesTheSkillsButNotTheEmergencyStop() {
    SkillsPanel panel;
    panel.setSelectedPerson(3);
    panel.setLinkUp(false);
    for (const SkillSpec& s : skillSpecs())
      QVERIFY2(!panel.skillButton(s.name)->isEnabled(), qPrintable(s.name));
    QVERIFY(!panel.stopButton()->isEnabled());
    QVERIFY(panel.emergencyButton()->isEnabled());
    panel.setLinkUp(true);
    for (const SkillSpec& s : skillSpecs())
      QVERIFY2(panel.skillButton(s.name)->isEnabled(), qPrintable(s.name));
    QVERIFY(panel.stopButton()->isEnabled());
  }

  void lookForPerson_emitsStartSkillWithTheDefaults() {
    SkillsPanel panel;
    panel.setLinkUp(true);
    QSignalSpy spy(&panel, &SkillsPanel::startSkill);
    QTest::mouseClick(panel.skillButton(QStringLiteral("LookForPerson")), Qt::LeftButton);
    QCOMPARE(spy.count(), 1);
    const auto args = spy.takeFirst();
    QCOMPARE(args.at(0).toString(), QStringLiteral("LookForPerson"));
    const auto params = args.at(1).value<Params>();
    QCOMPARE(params.value(QStringLiteral("near")), QStringLiteral("2.0"));
    QCOMPARE(params.value(QStringLiteral("amplitude_deg")), QStringLiteral("60"));
    QVERIFY(!params.contains(QStringLiteral("track_id")));
    QVERIFY2(panel.commandText(QStringLiteral("LookForPerson")).contains(QStringLiteral("pending")),
             qPrintable(panel.commandText(QStringLiteral("LookForPerson"))));
  }

  void robotConfig_givesDefaultsAndRanges_keepsTypedValues_disablesWhatItLacks() {
    SkillsPanel panel;
    panel.setLinkUp(true);
    panel.parameterEdit("Interact", "far")->setText("1.5");  // typed before the config came
    // A robot with other defaults, no Follow Person, and Look For Person's near in 0.3..8 m.
    std::vector<heed::net::SkillInfo> robot = {
        {"LookForPerson",
         {{"near", "double", 0.3, 8.0, "m", "people nearer than this are taken", "2.500000"},
          {"amplitude_deg", "double", 5, 139, "deg", "half-width of the sweep", "45"}}},
        {"FacePerson", {}},
        {"Interact", {{"far", "double", 0.5, 6.0, "m", "followed beyond", "1.2"}}}};
    panel.setRobotSkills(robot);
    QCOMPARE(panel.parameterEdit("LookForPerson", "near")->text(), QStringLiteral("2.5"));
    QCOMPARE(panel.parameterEdit("LookForPerson", "amplitude_deg")->text(), QStringLiteral("45"));
    QCOMPARE(panel.parameterEdit("Interact", "far")->text(), QStringLiteral("1.5"));  // kept
    QVERIFY(panel.parameterEdit("LookForPerson", "near")->toolTip().contains("0.3"));
    panel.setSelectedPerson(4);
    QVERIFY(!panel.skillButton("FollowPerson")->isEnabled());
    QVERIFY(panel.skillButton("FollowPerson")->toolTip().contains("does not offer"));
    QVERIFY(panel.commandText("FollowPerson").contains("not offered"));
    QVERIFY(panel.skillButton("FacePerson")->isEnabled());
    // Outside the robot's range: refused here with the range, nothing sent.
    QSignalSpy spy(&panel, &SkillsPanel::startSkill);
    panel.parameterEdit("LookForPerson", "near")->setText("12");
    QTest::mouseClick(panel.skillButton("LookForPerson"), Qt::LeftButton);
    QCOMPARE(spy.count(), 0);
    QVERIFY2(panel.commandText("LookForPerson").contains("from 0.3 to 8"),
             qPrintable(panel.commandText("LookForPerson")));
    panel.parameterEdit("LookForPerson", "near")->setText("3");
    QTest::mouseClick(panel.skillButton("LookForPerson"), Qt::LeftButton);
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.takeFirst().at(1).value<Params>().value("near"), QStringLiteral("3"));
  }

  void personSkills_needASelection_andCarryItsTrack() {
    SkillsPanel panel;
    panel.setLinkUp(true);
    QVERIFY(!panel.skillButton(QStringLiteral("FollowPerson"))->isEnabled());
    panel.setSelectedPerson(12);
    QSignalSpy spy(&panel, &SkillsPanel::startSkill);
    panel.parameterEdit(QStringLiteral("FollowPerson"), QStringLiteral("distance"))
        ->setText(QStringLiteral("1.2"));
    QTest::mouseClick(panel.skillButton(QStringLiteral("FollowPerson")), Qt::LeftButton);
    const auto params = spy.takeFirst().at(1).value<Params>();
    QCOMPARE(params.value(QStringLiteral("track_id")), QStringLiteral("12"));
    QCOMPARE(params.value(QStringLiteral("distance")), QStringLiteral("1.2"));
  }

  void commandStates_showOkAndTheRefusalMessage() {
    SkillsPanel panel;
    panel.setCommandState(QStringLiteral("FacePerson"), CommandState::Refused,
                          QStringLiteral("no track 12"));
    QVERIFY(panel.commandText(QStringLiteral("FacePerson"))
                .contains(QStringLiteral("refused: no track 12")));
    panel.setCommandState(SkillsPanel::kStop, CommandState::Ok);
    QVERIFY(panel.commandText(SkillsPanel::kStop).contains(QStringLiteral("ok")));
  }

  void notices_showHowCommandsEnded_andWhoSentThem() {
    SkillsPanel panel;
    panel.setClientName(QStringLiteral("console-a"));
    heed::net::CommandNotice n;
    n.client = "console-a";
    n.command = "StartSkill LookForPerson";
    panel.showNotice(n);
    QVERIFY(panel.commandText(QStringLiteral("LookForPerson")).contains(QStringLiteral("ok")));
    n.client = "console-b";
    n.command = "EmergencyStop engage";
    panel.showNotice(n);
    QVERIFY2(
        panel.commandText(SkillsPanel::kEmergencyStop).contains(QStringLiteral("by console-b")),
        qPrintable(panel.commandText(SkillsPanel::kEmergencyStop)));
    n.command = "StartSkill FollowPerson";
    n.code = 3;
    n.message = "no track 4";
    panel.showNotice(n);
    QVERIFY(panel.commandText(QStringLiteral("FollowPerson"))
                .contains(QStringLiteral("refused: no track 4 (by console-b)")));
    n.command = "SetParameter a = b";  // not a panel command
    panel.showNotice(n);
  }

  void emergencyButton_engagesThenReleases() {
    SkillsPanel panel;
    QSignalSpy spy(&panel, &SkillsPanel::emergencyStop);
    QTest::mouseClick(panel.emergencyButton(), Qt::LeftButton);
    QCOMPARE(spy.takeFirst().at(0).toBool(), true);
    panel.setEmergencyStopEngaged(true);
    QVERIFY(panel.emergencyButton()->text().contains(QStringLiteral("RELEASE")));
    QTest::mouseClick(panel.emergencyButton(), Qt::LeftButton);
    QCOMPARE(spy.takeFirst().at(0).toBool(), false);
  }

  void space_engagesTheEmergencyStop() {
    SkillsPanel panel;
    panel.show();
    QVERIFY(QTest::qWaitForWindowActive(&panel));
    QCOMPARE(panel.emergencyShortcut()->key(), QKeySequence(Qt::Key_Space));
    QSignalSpy spy(&panel, &SkillsPanel::emergencyStop);
    QTest::keyClick(&panel, Qt::Key_Space);
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.takeFirst().at(0).toBool(), true);
    panel.setEmergencyStopEngaged(true);
    QTest::keyClick(&panel, Qt::Key_Space);  // never releases
    QCOMPARE(spy.takeFirst().at(0).toBool(), true);
  }

  void space_inAParameterField_isTypedNotAStop() {
    SkillsPanel panel;
    panel.show();
    QVERIFY(QTest::qWaitForWindowActive(&panel));
    QLineEdit* edit = panel.parameterEdit(QStringLiteral("LookForPerson"), QStringLiteral("near"));
    edit->setFocus();
    edit->setValidator(nullptr);  // the number validator would refuse the space
    edit->setCursorPosition(edit->text().size());
    QSignalSpy spy(&panel, &SkillsPanel::emergencyStop);
    QTest::keyClick(edit, Qt::Key_Space);
    QCOMPARE(spy.count(), 0);
    QCOMPARE(edit->text(), QStringLiteral("2.0 "));
  }
};

QTEST_MAIN(TestSkillsPanel)
#include "tst_skills_panel.moc"
