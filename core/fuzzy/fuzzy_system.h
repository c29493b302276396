#pragma once
// A live, editable fuzzy engine (core/README.md §9): holds the current Engine as an immutable
// snapshot and replaces it whole on every accepted edit.
//
// Threading: every member is safe to call from any thread. snapshot() returns a
// std::shared_ptr<const Engine> that stays valid and unchanged however the system is edited
// afterwards; evaluate on it (with your own Workspace) while another thread edits. Edits are
// serialised; each one is validated on a copy (finite, ordered parameters inside the range,
// known variables and terms, every rule parses) and published with one pointer swap — or
// refused with the reason, leaving the current engine untouched.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "core/common/result.h"
#include "core/fuzzy/engine.h"

namespace heed::core::fuzzy {

class FuzzySystem {
 public:
  // An extra check every published engine must pass (e.g. "has inputs Distance, Angle").
  using Requirement = std::function<Status(const Engine&)>;

  explicit FuzzySystem(Engine engine, Requirement requirement = {});
  static Result<FuzzySystem> fromFll(const std::string& text, Requirement requirement = {});
  static Result<FuzzySystem> fromFile(const std::string& path, Requirement requirement = {});
  FuzzySystem(FuzzySystem&&) noexcept;
  FuzzySystem& operator=(FuzzySystem&&) noexcept;
  ~FuzzySystem();

  std::shared_ptr<const Engine> snapshot() const;
  std::uint64_t version() const;  // increases by one with every accepted edit
  // The engine and its version, read together (a frame says which edit it was computed with).
  std::shared_ptr<const Engine> snapshot(std::uint64_t& version) const;

  // Replaces a term's parameters (same type) or its type and parameters.
  Status setTerm(const std::string& variable, const std::string& term,
                 std::span<const double> params);
  Status setTerm(const std::string& variable, const std::string& term, const std::string& type,
                 std::span<const double> params);
  // Makes the term Function <formula> (fuzzylite's syntax; names the engine's variables and x).
  Status setFunction(const std::string& variable, const std::string& term,
                     const std::string& formula);
  Status setRule(size_t index, const std::string& text, size_t block = 0);
  Status addRule(const std::string& text, size_t block = 0);
  Status removeRule(size_t index, size_t block = 0);
  Status loadFll(const std::string& text);
  std::string exportFll() const;

 private:
  struct State;
  Status publish(EngineSpec spec);
  // Replaces the named term by make()'s, validated in its variable's range, and publishes.
  Status replaceTerm(const std::string& variable, const std::string& term,
                     const std::function<Result<Term>()>& make);
  std::unique_ptr<State> state_;
};

}  // namespace heed::core::fuzzy
