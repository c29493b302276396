#pragma once
// ParameterRegistry: the named parameters an operator may change while the robot runs
// (SetParameter), each with its type, range, unit and help, so that GetConfig can list them
// and a refusal can say why. A parameter's setter runs on the thread that calls set().
// Threading: every member is thread-safe; setters must be thread-safe themselves.
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "net/command.h"

namespace heed::robot {

class ParameterRegistry {
 public:
  enum class Type { Double, Int, Bool };
  struct Entry {
    std::string key;
    Type type = Type::Double;
    double min = 0, max = 0;
    std::string unit, help;
    std::function<double()> get;
    std::function<core::Status(double)> set;
  };

  void add(Entry e);
  // Parses `text` for the key's type, checks the range and calls the setter.
  core::Status set(const std::string& key, const std::string& text);
  core::Result<double> get(const std::string& key) const;
  std::vector<net::ParameterInfo> describe() const;
  std::map<std::string, std::string> values() const;

 private:
  mutable std::mutex mu_;
  std::map<std::string, Entry> entries_;
};

const char* toString(ParameterRegistry::Type t);

}  // namespace heed::robot
