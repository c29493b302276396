#include "robot/server/parameter_registry.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace heed::robot {

const char* toString(ParameterRegistry::Type t) {
  switch (t) {
    case ParameterRegistry::Type::Double:
      return "double";
    case ParameterRegistry::Type::Int:
      return "int";
    case ParameterRegistry::Type::Bool:
      return "bool";
  }
  return "?";
}

namespace {

std::string show(double v, ParameterRegistry::Type t) {
  if (t == ParameterRegistry::Type::Bool) return v != 0 ? "true" : "false";
  if (t == ParameterRegistry::Type::Int) return std::to_string(static_cast<long long>(v));
  std::ostringstream os;
  os << v;
  return os.str();
}

core::Result<double> parse(const ParameterRegistry::Entry& e, const std::string& text) {
  if (e.type == ParameterRegistry::Type::Bool) {
    if (text == "true" || text == "1" || text == "on") return 1.0;
    if (text == "false" || text == "0" || text == "off") return 0.0;
    return core::makeError(e.key + " takes true or false, not '" + text + "'");
  }
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    return core::makeError(e.key + " takes a number, not '" + text + "'");
  if (e.type == ParameterRegistry::Type::Int && v != std::floor(v))
    return core::makeError(e.key + " takes a whole number, not '" + text + "'");
  if (v < e.min || v > e.max)
    return core::makeError(e.key + " = " + text + " is outside its range [" + show(e.min, e.type) +
                           ", " + show(e.max, e.type) + "]" + (e.unit.empty() ? "" : " " + e.unit));
  return v;
}

}  // namespace

void ParameterRegistry::add(Entry e) {
  std::lock_guard lk(mu_);
  const std::string key = e.key;
  entries_[key] = std::move(e);
}

core::Status ParameterRegistry::set(const std::string& key, const std::string& text) {
  Entry e;
  {
    std::lock_guard lk(mu_);
    auto it = entries_.find(key);
    if (it == entries_.end()) {
      std::string near;
      const std::string prefix = key.substr(0, key.find('.') + 1);
      for (const auto& [k, _] : entries_)
        if (!prefix.empty() && k.rfind(prefix, 0) == 0) near += (near.empty() ? "" : ", ") + k;
      return core::makeError(
          "no parameter '" + key + "'" +
          (near.empty() ? " (GetConfig lists them)" : "; did you mean: " + near));
    }
    e = it->second;
  }
  auto v = parse(e, text);
  if (!v) return v.error();
  return e.set(*v);
}

core::Result<double> ParameterRegistry::get(const std::string& key) const {
  std::lock_guard lk(mu_);
  auto it = entries_.find(key);
  if (it == entries_.end()) return core::makeError("no parameter '" + key + "'");
  return it->second.get();
}

std::vector<net::ParameterInfo> ParameterRegistry::describe() const {
  std::lock_guard lk(mu_);
  std::vector<net::ParameterInfo> out;
  for (const auto& [k, e] : entries_)
    out.push_back({k, toString(e.type), e.min, e.max, e.unit, e.help, show(e.get(), e.type)});
  return out;
}

std::map<std::string, std::string> ParameterRegistry::values() const {
  std::lock_guard lk(mu_);
  std::map<std::string, std::string> out;
  for (const auto& [k, e] : entries_) out[k] = show(e.get(), e.type);
  return out;
}

}  // namespace heed::robot
