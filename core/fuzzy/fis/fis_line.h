#pragma once
// One line of a .fis file as fuzzylite 6's FisImporter sees it, with the file column of every
// character kept for diagnostics, and the pieces of it the importer reads: words, numbers,
// names. Internal to the FIS importer (fis_importer.h is the public interface).
#include <optional>
#include <string>
#include <vector>

namespace heed::core::fuzzy::fis {

// fuzzylite compares rule codes and weights with their meanings within this tolerance.
constexpr double kTolerance = 1e-6;

bool near(double a, double b);  // equal within kTolerance
bool space(char c);
std::string trim(const std::string& s);
// File text in a message, quoted and shortened so that a huge line cannot make a huge message.
std::string quoted(const std::string& s);
std::string numberText(double v);  // as an ostream writes it
// A whole word as a number ("nan", "inf", a leading '+' allowed); false if it is not one.
bool parseNumber(std::string t, double& v);
// fuzzylite's Op::validName: names keep only letters, digits, '_' and '.' ("unnamed" if blank).
std::string validName(const std::string& s);

struct Line {
  int number = 0;              // 1-based line number in the file
  std::string text;            // comments ('//', '#') cut, single quotes removed, trimmed
  std::vector<int> columns;    // the file column (1-based) of every character of text
  int column(size_t i) const;  // of text[i]; past the end, one after the last
};

// nullopt for a blank line or a comment ('%' first, or nothing before '//' or '#').
std::optional<Line> clean(const std::string& raw, int number);

struct Word {
  std::string text;
  int column = 1;
};

// The words of l.text[begin, end), split at white space (and at brackets when asked).
std::vector<Word> words(const Line& l, size_t begin, size_t end, bool brackets = false);

}  // namespace heed::core::fuzzy::fis
