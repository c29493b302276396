// An install runs on its own (issue 11): `cmake --install` into a temporary prefix, then the
// installed heed-eval frame and heed-fuzzy trace run from a working directory outside the
// source tree and read the resources installed in PREFIX/share/heed. Every file of resources/
// must be installed, no installed binary may hold a path of the source or build tree, and a tool
// must refuse to run, naming the file, when one is missing.
#include <QtTest/QtTest>

#include <QDirIterator>
#include <QProcess>
#include <QTemporaryDir>

#include <nlohmann/json.hpp>

#include "app/tool_run.h"
#include "support/test_data.h"

namespace {

using heed::test::ToolRun;

// Runs `program` with `cwd` as the working directory (never the source or build tree).
ToolRun runIn(const QString& cwd, const QString& program, const QStringList& args) {
  return heed::test::runProgram(program, args, cwd);
}

QString report(const ToolRun& r) { return QString::fromUtf8(r.out + "\n" + r.err); }

// The files below `root`, relative to it.
QStringList filesBelow(const QString& root) {
  QStringList files;
  QDirIterator it(root, QDir::Files, QDirIterator::Subdirectories);
  while (it.hasNext()) files << QDir(root).relativeFilePath(it.next());
  files.sort();
  return files;
}

}  // namespace

class TestInstall : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(prefix_.isValid() && work_.isValid());
    // Under the temporary prefix's own folder: a working directory with no source tree.
    const ToolRun r = runIn(work_.path(), HEED_CMAKE_COMMAND,
                            {"--install", HEED_BINARY_DIR, "--prefix", prefix_.path()});
    QVERIFY2(r.exit_code == 0, qPrintable(report(r)));
  }

  void install_everyResource_inShareHeed() {
    QStringList shipped = filesBelow(QString(HEED_SOURCE_DIR) + "/resources");
    shipped.removeIf([](const QString& f) { return f.startsWith("screenshots/"); });  // docs
    QVERIFY(!shipped.isEmpty());
    const QStringList installed = filesBelow(prefix_.filePath("share/heed"));
    for (const QString& f : shipped)
      QVERIFY2(installed.contains(f), qPrintable("not installed: " + f));
    for (const char* tool : {"heed-eval", "heed-bench", "heed-fuzzy", "heed-robot"})
      QVERIFY2(QFileInfo(prefix_.filePath(QString("bin/") + tool)).isExecutable(), tool);
  }

  // An installed (or packaged) tool must not depend on, or reveal, the folder it was built in:
  // no path of the source or build tree is compiled into it.
  void installedTools_noSourceOrBuildPathInside() {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
    QSKIP("a sanitizer build embeds source locations for its own reports (not a shipped build)");
#endif
    const QByteArray source = QByteArray(HEED_SOURCE_DIR) + "/";
    const QByteArray binary = QByteArray(HEED_BINARY_DIR) + "/";
    for (const QString& f : filesBelow(prefix_.filePath("bin"))) {
      QFile file(prefix_.filePath("bin/" + f));
      QVERIFY2(file.open(QIODevice::ReadOnly), qPrintable(f));
      const QByteArray bytes = file.readAll();
      QVERIFY2(!bytes.contains(source), qPrintable(f + " holds the path " + source));
      QVERIFY2(!bytes.contains(binary), qPrintable(f + " holds the path " + binary));
    }
  }

  void fuzzyTrace_installedRuleBase_sameTraceAsTheBuildTree() {
    const QStringList inputs{"Distance=1.5", "Angle=10", "Attention=0.9"};
    const ToolRun installed =
        runIn(work_.path(), prefix_.filePath("bin/heed-fuzzy"),
              QStringList{"trace", prefix_.filePath("share/heed/fuzzy/interest.fll")} + inputs);
    QVERIFY2(installed.exit_code == 0, qPrintable(report(installed)));
    QVERIFY2(installed.out.startsWith("engine "), installed.out.constData());
    QVERIFY2(installed.out.contains("crisp Interest = "), installed.out.constData());
    const ToolRun built = heed::test::runTool(
        "heed-fuzzy",
        QStringList{"trace", QString(HEED_SOURCE_DIR) + "/resources/fuzzy/interest.fll"} + inputs);
    QCOMPARE(installed.out, built.out);
  }

  void evalFrame_installedTool_samePeopleAsTheBuildTree() {
    const QString dir = QString(HEED_SHARED_DATA) + "/rgbd/five_people/";
    if (!QFileInfo::exists(dir + "color.png"))
      HEED_MISSING_DATA("HEED_SHARED_DATA/rgbd/five_people is missing");
    const ToolRun installed =
        runIn(work_.path(), prefix_.filePath("bin/heed-eval"), frameArgs(dir));
    QVERIFY2(installed.exit_code == 0, qPrintable(report(installed)));
    const ToolRun built = heed::test::runTool("heed-eval", frameArgs(dir));
    QVERIFY2(built.exit_code == 0, qPrintable(report(built)));
    const auto a = nlohmann::json::parse(installed.out.toStdString(), nullptr, false);
    const auto b = nlohmann::json::parse(built.out.toStdString(), nullptr, false);
    QVERIFY2(a.is_object() && a.contains("candidates"), installed.out.constData());
    // The five people of the frame (tst_rgbd_five_people checks where they are).
    QCOMPARE(a["candidates"].size(), size_t(5));
    QVERIFY2(a["candidates"] == b["candidates"], installed.out.constData());
  }

  void evalFrame_installedRuleBaseMissing_refusedNamingIt() {
    const QString dir = QString(HEED_SHARED_DATA) + "/rgbd/five_people/";
    if (!QFileInfo::exists(dir + "color.png"))
      HEED_MISSING_DATA("HEED_SHARED_DATA/rgbd/five_people is missing");
    const QString fll = prefix_.filePath("share/heed/fuzzy/interest_approach.fll");
    QVERIFY(QFile::rename(fll, fll + ".away"));
    const ToolRun r = runIn(work_.path(), prefix_.filePath("bin/heed-eval"), frameArgs(dir));
    QVERIFY(QFile::rename(fll + ".away", fll));
    QVERIFY2(r.exit_code != 0, qPrintable(report(r)));
    QVERIFY2(r.err.contains("share/heed/fuzzy/interest_approach.fll"), r.err.constData());
  }

  // `cpack -G DEB`: the robot-side package `heed` (robot server, tools, resources) needs no Qt,
  // so a robot installs it without a desktop; `heed-console` holds the Qt tools and depends
  // on it. Library dependencies from dpkg-shlibdeps (dpkg-dev, part of build-essential).
  void debianPackages_robotSideWithoutQt_consoleDependsOnIt() {
    QTemporaryDir out;
    QVERIFY(out.isValid());
    const ToolRun r = runIn(HEED_BINARY_DIR, HEED_CPACK_COMMAND, {"-G", "DEB", "-B", out.path()});
    QVERIFY2(r.exit_code == 0, qPrintable(report(r)));
    auto deb = [&](const QString& name) {
      const QStringList found = QDir(out.path()).entryList({name + "_*.deb"}, QDir::Files);
      return found.isEmpty() ? QString() : out.filePath(found.first());
    };
    auto dpkgDeb = [](const QStringList& args) {
      const ToolRun d = heed::test::runProgram("dpkg-deb", args);
      return d.exit_code == 0 ? d.out : QByteArray("dpkg-deb failed: " + d.err);
    };
    const QString heed = deb("heed");
    QVERIFY2(!heed.isEmpty(), qPrintable(report(r)));
    const QByteArray depends = dpkgDeb({"-f", heed, "Depends"});
    QVERIFY2(depends.contains("libopencv-core") && depends.contains("libzmq5") &&
                 depends.contains("opencv-data"),
             depends.constData());
    QVERIFY2(!depends.contains("libqt6"), depends.constData());
    const QByteArray files = dpkgDeb({"-c", heed});
    for (const char* tool : {"heed-robot", "heed-eval", "heed-fuzzy"})
      QVERIFY2(files.contains(QByteArray("./usr/bin/") + tool), tool);
    QVERIFY(files.contains("./usr/share/heed/fuzzy/interest.fll"));
    QVERIFY(!files.contains("heed-console"));
#ifdef HEED_WITH_CONSOLE
    const QString console = deb("heed-console");
    QVERIFY2(!console.isEmpty(), qPrintable(report(r)));
    const QByteArray console_depends = dpkgDeb({"-f", console, "Depends"});
    QVERIFY2(console_depends.contains("heed (= ") && console_depends.contains("libqt6widgets6"),
             console_depends.constData());
    QVERIFY(dpkgDeb({"-c", console}).contains("./usr/bin/heed-console"));
#endif
  }

 private:
  static QStringList frameArgs(const QString& dir) {
    return {"frame",    "--rgbd",          dir + "color.png", dir + "depth.png",
            "--camera", dir + "meta.yaml", "--json"};
  }

  QTemporaryDir prefix_, work_;
};

QTEST_GUILESS_MAIN(TestInstall)
#include "tst_install.moc"
