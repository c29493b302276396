#pragma once
// Linguistic hedges as fuzzylite 6 defines them: not 1−x, very x², somewhat √x,
// extremely 2x² (x ≤ ½) else 1−2(1−x)², seldom √(x/2) (x ≤ ½) else 1−√((1−x)/2), any 1.
// Pure functions.
#include <cmath>
#include <optional>
#include <string>

namespace heed::core::fuzzy {

enum class Hedge { Not, Very, Somewhat, Extremely, Seldom, Any };

inline double apply(Hedge h, double x) {
  switch (h) {
    case Hedge::Not:
      return 1.0 - x;
    case Hedge::Very:
      return x * x;
    case Hedge::Somewhat:
      return std::sqrt(x);
    case Hedge::Extremely:
      return x <= 0.5 ? 2.0 * x * x : 1.0 - 2.0 * (1.0 - x) * (1.0 - x);
    case Hedge::Seldom:
      return x <= 0.5 ? std::sqrt(0.5 * x) : 1.0 - std::sqrt(0.5 * (1.0 - x));
    case Hedge::Any:
      return 1.0;
  }
  return x;
}

const char* toString(Hedge h);
std::optional<Hedge> parseHedge(const std::string& word);

}  // namespace heed::core::fuzzy
