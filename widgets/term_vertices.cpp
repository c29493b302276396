#include "widgets/term_vertices.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace heed::widgets {

namespace fz = core::fuzzy;

std::vector<TermVertex> termVertices(const fz::Term& term) {
  return std::visit(
      [h = term.height()](const auto& s) -> std::vector<TermVertex> {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, fz::Triangle>) {
          return {{s.a, 0, 0}, {s.b, h, 1}, {s.c, 0, 2}};
        } else if constexpr (std::is_same_v<S, fz::Trapezoid>) {
          return {{s.a, 0, 0}, {s.b, h, 1}, {s.c, h, 2}, {s.d, 0, 3}};
        } else if constexpr (std::is_same_v<S, fz::Rectangle>) {
          return {{s.start, h, 0}, {s.end, h, 1}};
        } else if constexpr (std::is_same_v<S, fz::Ramp>) {
          return {{s.start, 0, 0}, {s.end, h, 1}};
        } else if constexpr (std::is_same_v<S, fz::Discrete>) {
          std::vector<TermVertex> v;  // each point moves along x; its y stays
          for (size_t i = 0; i < s.xs.size(); ++i) v.push_back({s.xs[i], h * s.ys[i], int(2 * i)});
          return v;
        } else {
          return {};
        }
      },
      term.shape);
}

std::vector<double> moveVertex(const fz::Term& term, int vertex, double x, double minimum,
                               double maximum) {
  std::vector<double> params = term.parameters();
  const auto vs = termVertices(term);
  if (vertex < 0 || vertex >= static_cast<int>(vs.size()) || !std::isfinite(x)) return params;
  // Parameters in their order along the axis; a falling Ramp runs the other way.
  const int n = static_cast<int>(vs.size());
  const bool falling = std::holds_alternative<fz::Ramp>(term.shape) && vs[0].x > vs[1].x;
  const int before = falling ? vertex + 1 : vertex - 1;
  const int after = falling ? vertex - 1 : vertex + 1;
  double lo = minimum, hi = maximum;
  if (before >= 0 && before < n) lo = std::max(lo, vs[size_t(before)].x);
  if (after >= 0 && after < n) hi = std::min(hi, vs[size_t(after)].x);
  if (lo > hi) return params;  // neighbours already outside the range: leave it to the spin boxes
  params[size_t(vs[size_t(vertex)].parameter)] = std::clamp(x, lo, hi);
  return params;
}

fz::Term withParameters(const fz::Term& term, const std::vector<double>& params) {
  auto made = fz::makeTerm(term.name, term.typeName(), params);
  if (!made.ok()) return term;
  fz::Term t = std::move(made).value();
  t.line = term.line;
  return t;
}

}  // namespace heed::widgets
