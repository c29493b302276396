// heed-fuzzy check FILE.fll|FILE.fis [--strict]: OK, or every problem with its line (exit 1);
// warnings (a .fis rule read as fuzzylite reads it, not as written) are printed either way.
#include <cstdio>
#include <memory>
#include <string>

#include "app/common/command_registry.h"
#include "app/fuzzy/fll_input.h"
#include "core/fuzzy/fis/fis_importer.h"
#include "core/fuzzy/fll/fll_importer.h"

namespace heed::app::fuzzy {
namespace {

struct CheckCommand {
  std::string file;
  bool strict = false;
};

void print(const std::string& file, const core::fuzzy::Diagnostic& p, const char* kind) {
  const std::string where =
      p.line > 0
          ? std::to_string(p.line) + (p.column > 0 ? ":" + std::to_string(p.column) : "") + ": "
          : " ";
  std::printf("%s:%s%s%s\n", file.c_str(), where.c_str(), kind, p.message.c_str());
}

int runCheck(const CheckCommand& c) {
  core::fuzzy::BuildOptions o;
  o.require_inside_range = c.strict;
  auto text = core::fuzzy::readTextFile(c.file);
  if (!text) {
    std::fprintf(stderr, "%s\n", text.message().c_str());
    return 1;
  }
  std::vector<core::fuzzy::Diagnostic> problems, warnings;
  if (isFis(c.file)) {
    auto parse = core::fuzzy::parseFis(*text);
    problems = parse.problems;
    warnings = parse.warnings;
    for (auto& p : core::fuzzy::Engine::check(parse.spec, o)) problems.push_back(p);
  } else {
    problems = core::fuzzy::checkFll(*text, o);
  }
  for (const auto& w : warnings) print(c.file, w, "warning: ");
  if (problems.empty()) {
    std::printf("OK\n");
    return 0;
  }
  for (const auto& p : problems) print(c.file, p, "");
  return 1;
}

CommandAction defineCheck(CLI::App& cmd) {
  auto c = std::make_shared<CheckCommand>();
  cmd.add_option("file", c->file, "the rule base (.fll, or MATLAB .fis)")->required();
  cmd.add_flag("--strict", c->strict,
               "also apply the live-edit rule: every vertex inside its range");
  return [c] { return runCheck(*c); };
}

}  // namespace
}  // namespace heed::app::fuzzy

HEED_COMMAND("check", "check an FLL or FIS file: OK, or every problem with its line",
             heed::app::fuzzy::defineCheck);
