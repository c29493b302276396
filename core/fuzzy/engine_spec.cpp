#include "core/fuzzy/engine_spec.h"

namespace heed::core::fuzzy {

const InputVariable* EngineSpec::input(const std::string& n) const {
  for (const auto& v : inputs) {
    if (v.name == n) return &v;
  }
  return nullptr;
}

const OutputVariable* EngineSpec::output(const std::string& n) const {
  for (const auto& v : outputs) {
    if (v.name == n) return &v;
  }
  return nullptr;
}

std::string Diagnostic::toString() const {
  std::string s;
  if (line > 0) {
    s = "line " + std::to_string(line);
    if (column > 0) s += ", column " + std::to_string(column);
    s += ": ";
  } else if (column > 0) {
    s = "column " + std::to_string(column) + ": ";
  }
  return s + message;
}

std::string joinDiagnostics(const std::vector<Diagnostic>& problems) {
  std::string msg;
  for (const auto& d : problems) {
    if (!msg.empty()) msg += '\n';
    msg += d.toString();
  }
  return msg;
}

}  // namespace heed::core::fuzzy
