#include "core/fuzzy/rule/hedge.h"

namespace heed::core::fuzzy {

const char* toString(Hedge h) {
  switch (h) {
    case Hedge::Not:
      return "not";
    case Hedge::Very:
      return "very";
    case Hedge::Somewhat:
      return "somewhat";
    case Hedge::Extremely:
      return "extremely";
    case Hedge::Seldom:
      return "seldom";
    case Hedge::Any:
      return "any";
  }
  return "?";
}

std::optional<Hedge> parseHedge(const std::string& w) {
  if (w == "not") return Hedge::Not;
  if (w == "very") return Hedge::Very;
  if (w == "somewhat") return Hedge::Somewhat;
  if (w == "extremely") return Hedge::Extremely;
  if (w == "seldom") return Hedge::Seldom;
  if (w == "any") return Hedge::Any;
  return std::nullopt;
}

}  // namespace heed::core::fuzzy
