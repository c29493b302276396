#include "core/fuzzy/fuzzy_system.h"

#include <mutex>

#include "core/fuzzy/fll/fll_exporter.h"
#include "core/fuzzy/fll/fll_importer.h"

namespace heed::core::fuzzy {

struct FuzzySystem::State {
  mutable std::mutex pointer_mutex;  // guards engine / version (held only to copy the pointer)
  std::mutex edit_mutex;             // serialises read-modify-publish of edits
  std::shared_ptr<const Engine> engine;
  std::uint64_t version = 0;
  Requirement requirement;
};

namespace {
BuildOptions editOptions(const Engine& current) {
  BuildOptions o = current.options();
  o.require_inside_range = true;
  return o;
}
}  // namespace

FuzzySystem::FuzzySystem(Engine engine, Requirement requirement)
    : state_(std::make_unique<State>()) {
  state_->engine = std::make_shared<const Engine>(std::move(engine));
  state_->requirement = std::move(requirement);
}

FuzzySystem::FuzzySystem(FuzzySystem&&) noexcept = default;
FuzzySystem& FuzzySystem::operator=(FuzzySystem&&) noexcept = default;
FuzzySystem::~FuzzySystem() = default;

Result<FuzzySystem> FuzzySystem::fromFll(const std::string& text, Requirement requirement) {
  auto e = importFll(text);
  if (!e) return e.error();
  if (requirement) {
    if (auto s = requirement(*e); !s) return s.error();
  }
  return FuzzySystem(std::move(*e), std::move(requirement));
}

Result<FuzzySystem> FuzzySystem::fromFile(const std::string& path, Requirement requirement) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  auto s = fromFll(*text, std::move(requirement));
  if (!s) return makeError(path + ":\n" + s.message());
  return s;
}

std::shared_ptr<const Engine> FuzzySystem::snapshot() const {
  std::lock_guard lock(state_->pointer_mutex);
  return state_->engine;
}

std::shared_ptr<const Engine> FuzzySystem::snapshot(std::uint64_t& version) const {
  std::lock_guard lock(state_->pointer_mutex);
  version = state_->version;
  return state_->engine;
}

std::uint64_t FuzzySystem::version() const {
  std::lock_guard lock(state_->pointer_mutex);
  return state_->version;
}

Status FuzzySystem::publish(EngineSpec spec) {
  // Called with edit_mutex held.
  auto built = Engine::build(std::move(spec), editOptions(*snapshot()));
  if (!built) return built.error();
  if (state_->requirement) {
    if (auto s = state_->requirement(*built); !s) return s.error();
  }
  auto next = std::make_shared<const Engine>(std::move(*built));
  std::lock_guard lock(state_->pointer_mutex);
  state_->engine = std::move(next);
  ++state_->version;
  return {};
}

Status FuzzySystem::setTerm(const std::string& variable, const std::string& term,
                            std::span<const double> params) {
  // Look the type up on a snapshot; the typed overload revalidates under the edit lock.
  const auto engine = snapshot();
  const EngineSpec& spec = engine->spec();
  std::string type;
  for (const auto& v : spec.inputs) {
    if (v.name != variable) continue;
    for (const auto& t : v.terms) {
      if (t.name == term) type = t.typeName();
    }
  }
  for (const auto& v : spec.outputs) {
    if (v.name != variable) continue;
    for (const auto& t : v.terms) {
      if (t.name == term) type = t.typeName();
    }
  }
  if (type.empty()) {
    if (!spec.input(variable) && !spec.output(variable)) {
      return makeError("unknown variable '" + variable + "'");
    }
    return makeError("variable '" + variable + "' has no term '" + term + "'");
  }
  return setTerm(variable, term, type, params);
}

Status FuzzySystem::setTerm(const std::string& variable, const std::string& term,
                            const std::string& type, std::span<const double> params) {
  return replaceTerm(variable, term, [&] { return makeTerm(term, type, params); });
}

Status FuzzySystem::setFunction(const std::string& variable, const std::string& term,
                                const std::string& formula) {
  return replaceTerm(variable, term, [&]() -> Result<Term> {
    int column = 0;
    auto made = makeFunctionTerm(term, formula, &column);
    if (!made && column > 0) {
      return makeError(made.message() + " (formula column " + std::to_string(column) + ")");
    }
    return made;
  });
}

Status FuzzySystem::replaceTerm(const std::string& variable, const std::string& term,
                                const std::function<Result<Term>()>& make) {
  std::lock_guard edit(state_->edit_mutex);
  EngineSpec spec = snapshot()->spec();
  auto replace = [&](auto& vars) -> std::optional<Status> {
    for (auto& v : vars) {
      if (v.name != variable) continue;
      for (auto& t : v.terms) {
        if (t.name != term) continue;
        auto made = make();
        if (!made) return Status(made.error());
        made->line = t.line;
        if (auto s = validateTerm(*made, v.minimum, v.maximum, true); !s) {
          return Status(makeError("variable '" + variable + "': " + s.message()));
        }
        t = std::move(*made);
        return Status();
      }
      return Status(makeError("variable '" + variable + "' has no term '" + term + "'"));
    }
    return std::nullopt;
  };
  auto r = replace(spec.inputs);
  if (!r) r = replace(spec.outputs);
  if (!r) return makeError("unknown variable '" + variable + "'");
  if (!*r) return *r;
  return publish(std::move(spec));
}

Status FuzzySystem::setRule(size_t index, const std::string& text, size_t block) {
  std::lock_guard edit(state_->edit_mutex);
  EngineSpec spec = snapshot()->spec();
  if (block >= spec.blocks.size()) return makeError("no rule block " + std::to_string(block));
  auto& rules = spec.blocks[block].rules;
  if (index >= rules.size()) {
    return makeError("no rule " + std::to_string(index) + " (the block has " +
                     std::to_string(rules.size()) + " rules)");
  }
  rules[index] = {text, 0, 1};
  return publish(std::move(spec));
}

Status FuzzySystem::addRule(const std::string& text, size_t block) {
  std::lock_guard edit(state_->edit_mutex);
  EngineSpec spec = snapshot()->spec();
  if (block >= spec.blocks.size()) return makeError("no rule block " + std::to_string(block));
  spec.blocks[block].rules.push_back({text, 0, 1});
  return publish(std::move(spec));
}

Status FuzzySystem::removeRule(size_t index, size_t block) {
  std::lock_guard edit(state_->edit_mutex);
  EngineSpec spec = snapshot()->spec();
  if (block >= spec.blocks.size()) return makeError("no rule block " + std::to_string(block));
  auto& rules = spec.blocks[block].rules;
  if (index >= rules.size()) {
    return makeError("no rule " + std::to_string(index) + " (the block has " +
                     std::to_string(rules.size()) + " rules)");
  }
  rules.erase(rules.begin() + static_cast<std::ptrdiff_t>(index));
  return publish(std::move(spec));
}

Status FuzzySystem::loadFll(const std::string& text) {
  std::lock_guard edit(state_->edit_mutex);
  FllParse p = parseFll(text);
  if (!p.problems.empty()) {
    return makeError(joinDiagnostics(p.problems));
  }
  return publish(std::move(p.spec));
}

std::string FuzzySystem::exportFll() const { return fuzzy::exportFll(snapshot()->spec()); }

}  // namespace heed::core::fuzzy
