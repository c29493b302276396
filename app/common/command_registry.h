#pragma once
// Sub-commands of a multi-command tool (heed-eval, heed-bench, heed-fuzzy). Each command lives
// in its own .cpp and registers itself with HEED_COMMAND; main() only dispatches. A command
// declares its options on its own CLI11 sub-command and returns what runs once they are
// parsed, so --help, unknown options and bad values are handled in one place.
#include <functional>
#include <map>
#include <string>

#include <CLI/CLI.hpp>

namespace heed::app {

// What a command does once its command line is parsed; returns the exit code.
using CommandAction = std::function<int()>;
// Declares the command's options on `cmd`, bound to storage the returned action owns.
using CommandDefinition = std::function<CommandAction(CLI::App& cmd)>;

struct Command {
  std::string summary;
  CommandDefinition define;
};

inline std::map<std::string, Command>& commandRegistry() {
  static std::map<std::string, Command> registry;
  return registry;
}

struct CommandRegistrar {
  CommandRegistrar(const std::string& name, std::string summary, CommandDefinition define) {
    commandRegistry()[name] = Command{std::move(summary), std::move(define)};
  }
};

// Parses argv with every registered command as a sub-command and runs the chosen one. An
// exception escaping the command is reported with its name and exit code 1.
int dispatchCommand(const std::string& tool, const std::string& description, int argc, char** argv);

}  // namespace heed::app

#define HEED_CONCAT_INNER(a, b) a##b
#define HEED_CONCAT(a, b) HEED_CONCAT_INNER(a, b)
#define HEED_COMMAND(name, summary, define) \
  static ::heed::app::CommandRegistrar HEED_CONCAT(heed_command_, __LINE__)(name, summary, define)
