#pragma once
// heed-eval's --json report as the app tests read it: run the tool, take the one experiment,
// find a table's column by name.
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include "app/tool_run.h"

namespace heed::test {

inline ToolRun runEval(const QStringList& args) { return runTool("heed-eval", args); }

// Whether the heed-eval binary is in the build tree (an initTestCase check: the message says
// what to build).
inline bool evalBuilt() { return QFileInfo::exists(toolPath("heed-eval")); }
inline constexpr const char* kEvalNotBuilt =
    "heed-eval is not built (build the heed-eval target first)";

// The single experiment of a --json run (empty if the output is not one experiment's report).
inline QJsonObject onlyExperiment(const ToolRun& r) {
  QJsonParseError e;
  const QJsonDocument doc = QJsonDocument::fromJson(r.out, &e);
  if (e.error != QJsonParseError::NoError) return {};
  const QJsonArray ex = doc.object().value("experiments").toArray();
  return ex.size() == 1 ? ex.at(0).toObject() : QJsonObject();
}

// Index of the column `name` of a report table, −1 if it has none.
inline int column(const QJsonObject& table, const QString& name) {
  const QJsonArray cols = table.value("columns").toArray();
  for (int i = 0; i < cols.size(); ++i)
    if (cols.at(i).toString() == name) return i;
  return -1;
}

}  // namespace heed::test
