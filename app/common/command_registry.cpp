#include "app/common/command_registry.h"

#include <exception>
#include <iostream>

namespace heed::app {

int dispatchCommand(const std::string& tool, int argc, char** argv) {
  auto& reg = commandRegistry();
  auto usage = [&](std::ostream& os) {
    os << "usage: " << tool << " COMMAND [ARGS...]\n\ncommands:\n";
    for (const auto& [name, cmd] : reg) os << "  " << name << "\t" << cmd.summary << "\n";
    os << "\n'" << tool << " COMMAND --help' describes one command.\n";
  };
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  auto it = reg.find(argv[1]);
  if (it == reg.end()) {
    std::cerr << tool << ": unknown command '" << argv[1] << "'\n";
    usage(std::cerr);
    return 2;
  }
  std::vector<std::string> args(argv + 2, argv + argc);
  try {
    return it->second.run(args);
  } catch (const std::exception& e) {
    std::cerr << tool << " " << argv[1] << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace heed::app
