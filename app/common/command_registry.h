#pragma once
// Sub-commands of a multi-command tool (heed-eval, heed-bench). Each command lives in its own
// .cpp and registers itself with HEED_COMMAND; main() only dispatches.
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace heed::app {

using CommandFn = std::function<int(const std::vector<std::string>& args)>;

struct Command {
  std::string summary;
  CommandFn run;
};

inline std::map<std::string, Command>& commandRegistry() {
  static std::map<std::string, Command> registry;
  return registry;
}

struct CommandRegistrar {
  CommandRegistrar(const std::string& name, std::string summary, CommandFn fn) {
    commandRegistry()[name] = Command{std::move(summary), std::move(fn)};
  }
};

// Dispatches argv[1] to a registered command; prints the list on --help or an unknown name.
int dispatchCommand(const std::string& tool, int argc, char** argv);

}  // namespace heed::app

#define HEED_CONCAT_INNER(a, b) a##b
#define HEED_CONCAT(a, b) HEED_CONCAT_INNER(a, b)
#define HEED_COMMAND(name, summary, fn) \
  static ::heed::app::CommandRegistrar HEED_CONCAT(heed_command_, __LINE__)(name, summary, fn)
