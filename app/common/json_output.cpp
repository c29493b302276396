#include "app/common/json_output.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>

namespace heed::app {

namespace {
Json roundedNumber(double v, int significant) {
  if (!std::isfinite(v)) return nullptr;
  if (v == std::floor(v) && std::fabs(v) < 1e15) return static_cast<long long>(v);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  return std::strtod(buf, nullptr);
}
}  // namespace

Json roundedNumbers(const Json& j, int significant) {
  if (j.is_number_float()) return roundedNumber(j.get<double>(), significant);
  if (j.is_array()) {
    Json out = Json::array();
    for (const auto& e : j) out.push_back(roundedNumbers(e, significant));
    return out;
  }
  if (j.is_object()) {
    Json out = Json::object();
    for (const auto& [key, value] : j.items()) out[key] = roundedNumbers(value, significant);
    return out;
  }
  return j;
}

void printJson(std::ostream& os, const Json& j, int significant, int indent) {
  // Paths and names from the user may not be UTF-8: replace such bytes instead of failing.
  os << roundedNumbers(j, significant).dump(indent, ' ', false, Json::error_handler_t::replace)
     << "\n";
}

}  // namespace heed::app
