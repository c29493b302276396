#include "core/fuzzy/fis/fis_membership.h"

#include <algorithm>
#include <array>

namespace heed::core::fuzzy::fis {
namespace {

// A FIS membership function type and its FLL twin. MATLAB orders some parameters differently:
// FLL parameter i is FIS parameter order[i] (for the first n; one more is the height).
struct MfType {
  const char* fis;
  const char* fll;
  size_t n = 0;
  std::array<int, 4> order{};
};

const MfType kMfTypes[] = {{"trimf", Triangle::kName},
                           {"trapmf", Trapezoid::kName},
                           {"gaussmf", Gaussian::kName, 2, {1, 0}},  // [sigma mean] → mean sigma
                           {"gbellmf", Bell::kName, 3, {2, 0, 1}},  // [a b c] → center width slope
                           {"gauss2mf", GaussianProduct::kName, 4, {1, 0, 3, 2}},
                           {"sigmf", Sigmoid::kName, 2, {1, 0}},  // [a c] → inflection slope
                           {"dsigmf", SigmoidDifference::kName, 4, {1, 0, 2, 3}},
                           {"psigmf", SigmoidProduct::kName, 4, {1, 0, 2, 3}},
                           {"pimf", PiShape::kName},
                           {"smf", SShape::kName},
                           {"zmf", ZShape::kName},
                           {"constant", Constant::kName},
                           {"linear", Linear::kName},
                           {"binarymf", Binary::kName},
                           {"concavemf", Concave::kName},
                           {"cosinemf", Cosine::kName},
                           {"discretemf", Discrete::kName},
                           {"rampmf", Ramp::kName},
                           {"rectmf", Rectangle::kName},
                           {"spikemf", Spike::kName},
                           {"function", Function::kName}};

class MembershipReader {
 public:
  MembershipReader(const Line& l, const std::string& label, std::vector<Diagnostic>& problems)
      : l_(l), label_(label), problems_(problems) {}

  std::optional<Term> read(size_t value_at) {
    const std::string& t = l_.text;
    const size_t colon = t.find(':', value_at);
    const size_t comma = colon == std::string::npos ? colon : t.find(',', colon + 1);
    const auto type =
        comma == std::string::npos ? std::vector<Word>{} : words(l_, colon + 1, comma);
    if (type.size() != 1 || trim(t.substr(value_at, colon - value_at)).empty()) {
      return problem(l_.column(value_at),
                     ": expected 'name':'type',[parameters], found " + quoted(t.substr(value_at)));
    }
    if (const size_t extra = t.find_first_of(":,", comma + 1); extra != std::string::npos) {
      return problem(l_.column(extra), ": unexpected '" + std::string(1, t[extra]) +
                                           "' (parameters are separated by spaces)");
    }
    const std::string name = validName(trim(t.substr(value_at, colon - value_at)));
    return make(name, type[0], words(l_, comma + 1, t.size(), true));
  }

 private:
  std::nullopt_t problem(int column, const std::string& msg) {
    problems_.push_back({l_.number, column, label_ + msg});
    return std::nullopt;
  }

  std::optional<Term> make(const std::string& name, const Word& type,
                           const std::vector<Word>& params) {
    const MfType* mf = nullptr;
    for (const auto& m : kMfTypes) {
      if (type.text == m.fis) mf = &m;
    }
    const std::string fll = mf ? mf->fll : type.text;  // fuzzylite also takes its class names
    const auto known = termTypeNames();
    if (!mf && std::find(known.begin(), known.end(), type.text) == known.end()) {
      std::string names;
      for (const auto& m : kMfTypes) names += std::string(names.empty() ? "" : ", ") + m.fis;
      return problem(type.column, ": unknown membership function type " + quoted(type.text) + " (" +
                                      names + ")");
    }
    if (fll == Function::kName) return function(name, type, params);
    std::vector<double> values(params.size());
    for (size_t i = 0; i < params.size(); ++i) {
      if (parseNumber(params[i].text, values[i])) continue;
      return problem(params[i].column,
                     ": parameter " + quoted(params[i].text) + " is not a number");
    }
    if (mf && mf->n > 0 && values.size() >= mf->n) {
      const std::vector<double> fis = values;
      for (size_t i = 0; i < mf->n; ++i) values[i] = fis[static_cast<size_t>(mf->order[i])];
    }
    auto term = makeTerm(name, fll, values);
    if (term) return std::move(*term);
    return problem(type.column, " (" + type.text + "): " + term.message());
  }

  std::optional<Term> function(const std::string& name, const Word& type,
                               const std::vector<Word>& params) {
    std::string formula;  // fuzzylite joins the words without spaces
    for (const auto& w : params) formula += w.text;
    auto f = makeFunctionTerm(name, formula);
    if (f) return std::move(*f);
    return problem(params.empty() ? type.column : params[0].column, ": " + f.message());
  }

  const Line& l_;
  const std::string& label_;
  std::vector<Diagnostic>& problems_;
};

}  // namespace

std::optional<Term> readMembership(const Line& l, size_t value_at, const std::string& label,
                                   std::vector<Diagnostic>& problems) {
  return MembershipReader(l, label, problems).read(value_at);
}

}  // namespace heed::core::fuzzy::fis
