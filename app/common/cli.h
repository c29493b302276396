#pragma once
// Command-line parsing of every heed tool, on CLI11: options are declared once with their
// type, default and range, `--help` is generated from those declarations, and an unknown
// option, a value that is not a number or one out of range is refused with the option's name
// and exit code 2. Single-threaded (parsing happens before any work starts).
#include <string>

#include <CLI/CLI.hpp>

namespace heed::app {

constexpr int kUsageError = 2;  // exit code of a refused command line

// Settings every tool and sub-command shares: defaults shown in --help, options may follow
// positionals, and a sub-command's errors are its own.
void configureCommandLine(CLI::App& app);

// Parses argv into `app`. Returns -1 when the program should go on; otherwise the exit code,
// after printing the help (stdout, 0) or the error naming what was wrong (stderr, 2).
int parseCommandLine(CLI::App& app, int argc, const char* const* argv);

// The error of a refused command line in words, prefixed with the (sub-)command's name:
// "heed-bench perception: unknown option '--bogus'".
std::string describeParseError(const CLI::App& app, const CLI::ParseError& e);

// Validators with messages in the project's words (the numbers as the user would write them).
CLI::Validator inRange(double lo, double hi);          // lo ≤ v ≤ hi
CLI::Validator aboveAndAtMost(double lo, double hi);   // lo < v ≤ hi
CLI::Validator strictlyBetween(double lo, double hi);  // lo < v < hi
CLI::Validator positive();                             // v > 0
CLI::Validator nameEqualsValue();                      // NAME=VALUE with a non-empty NAME

// --interest RULEBASE, as heed-robot and heed-eval take it: a shipped rule base's name
// (interestRuleBases()) or an existing FLL file; app::interestFile() resolves it.
CLI::Option* addInterestOption(CLI::App& app, std::string& rule_base);

}  // namespace heed::app
