#include "app/common/cli.h"

#include "app/common/resource_dir.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <vector>

namespace heed::app {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// The command path of the deepest selected sub-command: "heed-eval run".
std::string commandPath(const CLI::App& app) {
  std::string path = app.get_name();
  const CLI::App* a = &app;
  while (!a->get_subcommands().empty()) {
    a = a->get_subcommands().front();
    path += " " + a->get_name();
  }
  return path;
}

// CLI11 lists the arguments it could not place after a colon.
std::vector<std::string> extraArguments(const CLI::ParseError& e) {
  std::string what = e.what();
  const auto colon = what.find(": ");
  std::vector<std::string> out;
  std::istringstream in(colon == std::string::npos ? what : what.substr(colon + 2));
  for (std::string a; in >> a;) out.push_back(a);
  return out;
}

CLI::Validator numeric(const std::string& description, bool (*ok)(double, double, double),
                       double lo, double hi) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !std::isfinite(v))
          return "'" + text + "' is not a number";
        return ok(v, lo, hi) ? std::string() : "'" + text + "' is not " + description;
      },
      description);
}

}  // namespace

void configureCommandLine(CLI::App& app) {
  app.option_defaults()->always_capture_default();
  app.allow_extras(false);
  app.positionals_at_end(false);
  app.get_formatter()->column_width(32);
}

std::string describeParseError(const CLI::App& app, const CLI::ParseError& e) {
  const std::string who = commandPath(app);
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    std::string out;
    for (const auto& a : extraArguments(e)) {
      if (!out.empty()) out += "\n";
      if (!a.empty() && a[0] == '-')
        out += who + ": unknown option '" + a + "'";
      else if (app.get_subcommands().empty())
        out += who + ": unknown command '" + a + "'";
      else
        out += who + ": unexpected argument '" + a + "'";
    }
    if (!out.empty()) return out;
  }
  return who + ": " + e.what();
}

int parseCommandLine(CLI::App& app, int argc, const char* const* argv) {
  try {
    app.parse(argc, argv);
    return -1;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e, std::cout, std::cerr);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e, std::cout, std::cerr);
  } catch (const CLI::ParseError& e) {
    // A tool that needs a sub-command reports a word it does not know as a command, not as a
    // missing one.
    if (dynamic_cast<const CLI::RequiredError*>(&e) && app.get_subcommands().empty() && argc >= 2 &&
        argv[1][0] != '-')
      std::cerr << app.get_name() << ": unknown command '" << argv[1] << "'\n";
    else
      std::cerr << describeParseError(app, e) << "\n";
    if (argc < 2)
      std::cerr << app.help();
    else
      std::cerr << "Run with --help for the options.\n";
    return kUsageError;
  }
}

CLI::Validator inRange(double lo, double hi) {
  return numeric(
      "in [" + number(lo) + ", " + number(hi) + "]",
      [](double v, double a, double b) { return v >= a && v <= b; }, lo, hi);
}

CLI::Validator aboveAndAtMost(double lo, double hi) {
  return numeric(
      "in (" + number(lo) + ", " + number(hi) + "]",
      [](double v, double a, double b) { return v > a && v <= b; }, lo, hi);
}

CLI::Validator strictlyBetween(double lo, double hi) {
  return numeric(
      "in (" + number(lo) + ", " + number(hi) + ")",
      [](double v, double a, double b) { return v > a && v < b; }, lo, hi);
}

CLI::Validator positive() {
  return numeric(
      "positive", [](double v, double, double) { return v > 0; }, 0, 0);
}

CLI::Validator nameEqualsValue() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto eq = text.find('=');
        if (eq == std::string::npos || eq == 0)
          return "needs NAME=VALUE (e.g. d=2.5), got '" + text + "'";
        return {};
      },
      "NAME=VALUE");
}

CLI::Option* addInterestOption(CLI::App& app, std::string& rule_base) {
  return app
      .add_option("--interest", rule_base,
                  "interest rule base: 'approach' (default: the fuzzy paper's rules and the "
                  "person's speed toward the robot), 'paper' (its 27 rules alone) or an FLL file")
      ->check(CLI::IsMember(interestRuleBases()) | CLI::ExistingFile);
}

}  // namespace heed::app
