#include "app/common/command_registry.h"

#include <exception>
#include <iostream>

#include <opencv2/core/utils/logger.hpp>

#include "app/common/cli.h"

namespace heed::app {

int dispatchCommand(const std::string& tool, const std::string& description, int argc,
                    char** argv) {
  // OpenCV's warnings (imread's "can't open/read file" …) would precede the tool's own
  // message, which says the same in the user's terms: only OpenCV's errors are let through.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  CLI::App app(description, tool);
  configureCommandLine(app);
  app.require_subcommand(1);
  std::map<const CLI::App*, CommandAction> actions;
  for (const auto& [name, command] : commandRegistry()) {
    CLI::App* sub = app.add_subcommand(name, command.summary);
    configureCommandLine(*sub);
    actions[sub] = command.define(*sub);
    // An empty list as a default says nothing in --help.
    for (CLI::Option* o : sub->get_options())
      if (o->get_default_str() == "[]") o->default_str("");
  }
  app.footer("'" + tool + " COMMAND --help' describes one command.");
  if (const int code = parseCommandLine(app, argc, argv); code >= 0) return code;
  const CLI::App* chosen = app.get_subcommands().front();
  try {
    return actions.at(chosen)();
  } catch (const std::exception& e) {
    std::cerr << tool << " " << chosen->get_name() << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace heed::app
