// heed-fuzzy check FILE.fll [--strict]: OK, or every problem with its line (exit 1).
#include <cstdio>
#include <memory>
#include <string>

#include "app/common/command_registry.h"
#include "core/fuzzy/fll/fll_importer.h"

namespace heed::app::fuzzy {
namespace {

struct CheckCommand {
  std::string file;
  bool strict = false;
};

int runCheck(const CheckCommand& c) {
  core::fuzzy::BuildOptions o;
  o.require_inside_range = c.strict;
  auto text = core::fuzzy::readTextFile(c.file);
  if (!text) {
    std::fprintf(stderr, "%s\n", text.message().c_str());
    return 1;
  }
  const auto problems = core::fuzzy::checkFll(*text, o);
  if (problems.empty()) {
    std::printf("OK\n");
    return 0;
  }
  for (const auto& p : problems) {
    const std::string where =
        p.line > 0 ? std::to_string(p.line) + (p.column > 0 ? ":" + std::to_string(p.column) : "") + ": " : " ";
    std::printf("%s:%s%s\n", c.file.c_str(), where.c_str(), p.message.c_str());
  }
  return 1;
}

CommandAction defineCheck(CLI::App& cmd) {
  auto c = std::make_shared<CheckCommand>();
  cmd.add_option("file", c->file, "the rule base (.fll)")->required();
  cmd.add_flag("--strict", c->strict, "also apply the live-edit rule: every vertex inside its range");
  return [c] { return runCheck(*c); };
}

}  // namespace
}  // namespace heed::app::fuzzy

HEED_COMMAND("check", "check an FLL file: OK, or every problem with its line", heed::app::fuzzy::defineCheck);
