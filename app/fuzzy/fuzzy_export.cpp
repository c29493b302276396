// heed-fuzzy export FILE.fll|FILE.fis [-o OUT.fll]: the engine as heed reads it, written as FLL
// that fuzzylite 6 reads back to the same engine (a .fis converted, an .fll normalised).
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "app/common/command_registry.h"
#include "app/fuzzy/fll_input.h"
#include "core/fuzzy/fll/fll_exporter.h"

namespace heed::app::fuzzy {
namespace {

struct ExportCommand {
  std::string file, out;
};

int runExport(const ExportCommand& c) {
  auto engine = loadEngine(c.file);
  if (!engine) {
    std::fprintf(stderr, "%s\n", engine.message().c_str());
    return 1;
  }
  const std::string fll = core::fuzzy::exportFll(engine->spec());
  if (c.out.empty()) {
    std::fwrite(fll.data(), 1, fll.size(), stdout);
    return 0;
  }
  std::ofstream f(c.out, std::ios::binary);
  f << fll;
  f.close();
  if (!f) {
    std::fprintf(stderr, "cannot write %s: check the folder exists and is writable\n",
                 c.out.c_str());
    return 1;
  }
  return 0;
}

CommandAction defineExport(CLI::App& cmd) {
  auto c = std::make_shared<ExportCommand>();
  cmd.add_option("file", c->file, "the rule base (.fll, or MATLAB .fis)")->required();
  cmd.add_option("-o,--output", c->out, "write the FLL here instead of standard output");
  return [c] { return runExport(*c); };
}

}  // namespace
}  // namespace heed::app::fuzzy

HEED_COMMAND("export", "write an FLL or FIS rule base as FLL (fuzzylite reads it back)",
             heed::app::fuzzy::defineExport);
