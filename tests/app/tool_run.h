#pragma once
// Runs one of heed's command-line tools from the build tree and collects what it printed:
// the app tests check the tools as a user runs them.
#include <QByteArray>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace heed::test {

struct ToolRun {
  int exit_code = -1;  // -1: crashed or timed out
  QByteArray out, err;
};

inline QString toolPath(const QString& tool) { return QString(HEED_BINARY_DIR) + "/bin/" + tool; }

// Runs `program` (any executable) with `cwd` as the working directory (empty: this one).
inline ToolRun runProgram(const QString& program, const QStringList& args, const QString& cwd = {},
                          int timeout_ms = 600000) {
  QProcess p;
  if (!cwd.isEmpty()) p.setWorkingDirectory(cwd);
  p.start(program, args);
  ToolRun r;
  if (!p.waitForFinished(timeout_ms)) {
    p.kill();
    p.waitForFinished();
    r.err = "timed out";
    return r;
  }
  r.exit_code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = p.readAllStandardOutput();
  r.err = p.readAllStandardError();
  return r;
}

inline ToolRun runTool(const QString& tool, const QStringList& args, int timeout_ms = 600000) {
  return runProgram(toolPath(tool), args, {}, timeout_ms);
}

}  // namespace heed::test
