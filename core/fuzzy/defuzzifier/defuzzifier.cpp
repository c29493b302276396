#include "core/fuzzy/defuzzifier/defuzzifier.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/fuzzy/term/term.h"
#include "core/fuzzy/tolerance.h"

namespace heed::core::fuzzy {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// fuzzylite's macheps: Bisector and the maxima compare samples with this tolerance, and so do
// we, so that plateaus of nearly equal samples are found the same way.
using tol::eq;
using tol::gt;
using tol::lt;

}  // namespace

const char* toString(DefuzzifierType t) {
  switch (t) {
    case DefuzzifierType::WeightedAverage:
      return "WeightedAverage";
    case DefuzzifierType::WeightedSum:
      return "WeightedSum";
    case DefuzzifierType::Centroid:
      return "Centroid";
    case DefuzzifierType::Bisector:
      return "Bisector";
    case DefuzzifierType::MeanOfMaximum:
      return "MeanOfMaximum";
    case DefuzzifierType::SmallestOfMaximum:
      return "SmallestOfMaximum";
    case DefuzzifierType::LargestOfMaximum:
      return "LargestOfMaximum";
  }
  return "?";
}

std::optional<DefuzzifierType> parseDefuzzifier(const std::string& n) {
  for (auto t :
       {DefuzzifierType::Centroid, DefuzzifierType::Bisector, DefuzzifierType::MeanOfMaximum,
        DefuzzifierType::SmallestOfMaximum, DefuzzifierType::LargestOfMaximum,
        DefuzzifierType::WeightedAverage, DefuzzifierType::WeightedSum}) {
    if (n == toString(t)) return t;
  }
  return std::nullopt;
}

std::string defuzzifierNames() {
  return "Centroid, Bisector, MeanOfMaximum, SmallestOfMaximum, LargestOfMaximum (with a "
         "resolution), WeightedAverage or WeightedSum (with Automatic, TakagiSugeno or Tsukamoto)";
}

const char* toString(WeightedType t) {
  switch (t) {
    case WeightedType::Automatic:
      return "Automatic";
    case WeightedType::TakagiSugeno:
      return "TakagiSugeno";
    case WeightedType::Tsukamoto:
      return "Tsukamoto";
  }
  return "?";
}

std::optional<WeightedType> parseWeightedType(const std::string& n) {
  for (auto t : {WeightedType::Automatic, WeightedType::TakagiSugeno, WeightedType::Tsukamoto}) {
    if (n == toString(t)) return t;
  }
  return std::nullopt;
}

double weightedDefuzzify(const Defuzzifier& d, std::span<const Activation> acts, double minimum,
                         double maximum, const TermContext* ctx) {
  if (acts.empty()) return kNaN;
  double sum = 0, weights = 0;
  for (const Activation& a : acts) {
    const double w = a.degree;
    const double z = d.weighted == WeightedType::TakagiSugeno
                         ? a.term->membership(w, ctx)
                         : a.term->tsukamoto(w, minimum, maximum, ctx);
    sum += w * z;
    weights += w;
  }
  return d.type == DefuzzifierType::WeightedSum ? sum : sum / weights;
}

double aggregatedMembership(std::span<const Activation> acts, SNorm aggregation, double x,
                            const TermContext* ctx) {
  double mu = 0.0;
  if (aggregation == SNorm::Maximum) {  // the usual case, without the norm dispatch per term
    for (const Activation& a : acts) {
      const double m = a.term->membership(x, ctx);
      const double g = a.implication == TNorm::Minimum ? (m < a.degree ? m : a.degree)
                                                       : apply(a.implication, a.degree, m);
      mu = g > mu ? g : mu;
    }
    return mu;
  }
  for (const Activation& a : acts) {
    mu = apply(aggregation, mu, apply(a.implication, a.degree, a.term->membership(x, ctx)));
  }
  return mu;
}

double sampledDefuzzify(const Defuzzifier& d, std::span<const Activation> acts, SNorm agg,
                        double minimum, double maximum, const TermContext* ctx) {
  if (acts.empty() || !std::isfinite(minimum + maximum) || d.resolution <= 0) return kNaN;
  const int n = d.resolution;
  const double dx = (maximum - minimum) / n;
  auto sample = [&](double x) { return aggregatedMembership(acts, agg, x, ctx); };
  switch (d.type) {
    case DefuzzifierType::Centroid: {
      double area = 0, moment = 0;
      for (int i = 0; i < n; ++i) {
        const double x = minimum + (i + 0.5) * dx;
        const double y = sample(x);
        moment += y * x;
        area += y;
      }
      return area > 0 ? moment / area : kNaN;
    }
    case DefuzzifierType::Bisector: {
      // fuzzylite 6: grow the smaller side's area from either end until the samples meet,
      // then interpolate by the inverse areas.
      int left = 0, right = 0;
      double left_area = 0, right_area = 0, x_left = minimum, x_right = maximum;
      for (int counter = n; counter > 0; --counter) {
        if (!gt(left_area, right_area)) {
          x_left = minimum + (left + 0.5) * dx;
          left_area += sample(x_left);
          ++left;
        } else {
          x_right = maximum - (right + 0.5) * dx;
          right_area += sample(x_right);
          ++right;
        }
      }
      const double total = left_area + right_area;
      return total > 0 ? (left_area * x_right + right_area * x_left) / total : kNaN;
    }
    case DefuzzifierType::WeightedAverage:
    case DefuzzifierType::WeightedSum:
      return kNaN;  // not integral: weightedDefuzzify
    case DefuzzifierType::MeanOfMaximum:
    case DefuzzifierType::SmallestOfMaximum:
    case DefuzzifierType::LargestOfMaximum: {
      double ymax = -1.0, x_smallest = minimum, x_largest = maximum;
      bool same_plateau = false;
      for (int i = 0; i < n; ++i) {
        const double x = minimum + (i + 0.5) * dx;
        const double y = sample(x);
        if (gt(y, ymax)) {
          ymax = y;
          x_smallest = x;
          x_largest = x;
          same_plateau = true;
        } else if (eq(y, ymax)) {
          if (d.type == DefuzzifierType::LargestOfMaximum || same_plateau) x_largest = x;
        } else if (lt(y, ymax)) {
          same_plateau = false;
        }
      }
      if (!(ymax > 0)) return kNaN;
      if (d.type == DefuzzifierType::SmallestOfMaximum) return x_smallest;
      if (d.type == DefuzzifierType::LargestOfMaximum) return x_largest;
      return 0.5 * (x_smallest + x_largest);
    }
  }
  return kNaN;
}

void CentroidScratch::reserve(size_t k) {
  breaks.reserve(4 * k + 2);
  splits.reserve(2 + k + 3 * k * (k > 0 ? k - 1 : 0) / 2 + 4);
  lines.reserve(2 * k);
  pieces.reserve(4 * 16 * (k + 1));
}

bool exactCentroidApplies(std::span<const Activation> acts, SNorm aggregation) {
  if (aggregation != SNorm::Maximum) return false;
  for (const Activation& a : acts) {
    if (!a.term->piecewiseLinear()) return false;
    if (a.implication != TNorm::Minimum && a.implication != TNorm::AlgebraicProduct) return false;
  }
  return true;
}

namespace {

void addVertices(const Term& t, std::vector<double>& out) {
  visitShape(t.shape, [&](const auto& s) {
    using S = std::decay_t<decltype(s)>;
    if constexpr (std::is_same_v<S, Triangle>) {
      out.insert(out.end(), {s.a, s.b, s.c});
    } else if constexpr (std::is_same_v<S, Trapezoid>) {
      out.insert(out.end(), {s.a, s.b, s.c, s.d});
    } else if constexpr (std::is_same_v<S, Rectangle> || std::is_same_v<S, Ramp>) {
      out.insert(out.end(), {s.start, s.end});
    } else if constexpr (std::is_same_v<S, Binary>) {
      out.push_back(s.start);
    } else if constexpr (std::is_same_v<S, Discrete>) {
      out.insert(out.end(), s.xs.begin(), s.xs.end());
    }
  });
}

// Crossing of two lines given by their values (p0, p1) and (q0, q1) at the ends of [x0, x1].
void addCrossing(double p0, double p1, double q0, double q1, double x0, double x1,
                 std::vector<double>& splits) {
  const double d0 = p0 - q0, d1 = p1 - q1;
  if ((d0 < 0 && d1 > 0) || (d0 > 0 && d1 < 0)) {
    const double t = d0 / (d0 - d1);
    splits.push_back(x0 + t * (x1 - x0));
  }
}

// The range's ends and every term's finite vertices strictly inside it, sorted, once each.
void collectBreaks(std::span<const Activation> acts, double minimum, double maximum,
                   std::vector<double>& breaks) {
  breaks.clear();
  breaks.push_back(minimum);
  breaks.push_back(maximum);
  for (const Activation& a : acts) {
    const size_t from = breaks.size();
    addVertices(*a.term, breaks);
    size_t w = from;
    for (size_t i = from; i < breaks.size(); ++i) {
      const double v = breaks[i];
      if (std::isfinite(v) && v > minimum && v < maximum) breaks[w++] = v;
    }
    breaks.resize(w);
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
}

// Each term is linear inside (x0, x0 + len): its line from two interior samples, so a jump at
// a vertex (Rectangle) is seen from the inside; stores the implied g_k's values at both ends.
// False when no term is above zero there.
[[gnu::always_inline]] inline bool impliedLines(std::span<const Activation> acts, double x0,
                                                double len, std::vector<double>& lines) {
  lines.clear();
  bool any = false;
  for (const Activation& a : acts) {
    const double ta = a.term->membership(x0 + 0.25 * len);
    const double tb = a.term->membership(x0 + 0.75 * len);
    double v0 = 1.5 * ta - 0.5 * tb, v1 = 1.5 * tb - 0.5 * ta;  // line values at x0, x1
    if (a.implication == TNorm::AlgebraicProduct) {
      v0 *= a.degree;
      v1 *= a.degree;
    }
    lines.push_back(v0);
    lines.push_back(v1);
    any = any || ta > 0 || tb > 0;
  }
  return any;
}

// [x0, x1] split at every crossing of two implied lines and of a line with its clip level.
[[gnu::always_inline]] inline void collectSplits(std::span<const Activation> acts,
                                                 const std::vector<double>& lines, double x0,
                                                 double x1, std::vector<double>& splits) {
  const size_t k = acts.size();
  splits.clear();
  splits.push_back(x0);
  splits.push_back(x1);
  for (size_t i = 0; i < k; ++i) {
    const bool clip_i = acts[i].implication == TNorm::Minimum;
    const double p0 = lines[2 * i], p1 = lines[2 * i + 1], wi = acts[i].degree;
    if (clip_i) addCrossing(p0, p1, wi, wi, x0, x1, splits);
    for (size_t j = i + 1; j < k; ++j) {
      const bool clip_j = acts[j].implication == TNorm::Minimum;
      const double q0 = lines[2 * j], q1 = lines[2 * j + 1], wj = acts[j].degree;
      addCrossing(p0, p1, q0, q1, x0, x1, splits);
      if (clip_j) addCrossing(p0, p1, wj, wj, x0, x1, splits);
      if (clip_i) addCrossing(wi, wi, q0, q1, x0, x1, splits);
    }
  }
  std::sort(splits.begin(), splits.end());
}

// (The two helpers above are forced inline: called per vertex interval, a call each cost the
// 5-rule engine ~10 % of its rate.)
// Calls piece(xa, fa, xb, fb) for every linear piece of the aggregated set max_k g_k(x) on
// [minimum, maximum], left to right; with `keep`, also stores them in s.pieces.
template <class Piece>
void forEachLinearPiece(std::span<const Activation> acts, double minimum, double maximum,
                        CentroidScratch& s, bool keep, Piece&& piece) {
  s.pieces.clear();
  if (acts.empty() || !std::isfinite(minimum + maximum) || !(maximum > minimum)) return;
  collectBreaks(acts, minimum, maximum, s.breaks);
  const size_t k = acts.size();
  auto emit = [&](double xa, double fa, double xb, double fb) {
    if (keep) s.pieces.insert(s.pieces.end(), {xa, fa, xb, fb});
    piece(xa, fa, xb, fb);
  };
  for (size_t b = 0; b + 1 < s.breaks.size(); ++b) {
    const double x0 = s.breaks[b], x1 = s.breaks[b + 1];
    const double len = x1 - x0;
    if (!(len > 0)) continue;
    if (!impliedLines(acts, x0, len, s.lines)) {  // every term is 0 here
      emit(x0, 0.0, x1, 0.0);
      continue;
    }
    collectSplits(acts, s.lines, x0, x1, s.splits);
    auto f = [&](double x) {  // the aggregated set on [x0, x1] from the lines
      const double t = (x - x0) / len;
      double mu = 0;
      for (size_t i = 0; i < k; ++i) {
        double g = s.lines[2 * i] + t * (s.lines[2 * i + 1] - s.lines[2 * i]);
        if (acts[i].implication == TNorm::Minimum) g = std::min(g, acts[i].degree);
        mu = std::max(mu, g);
      }
      return mu;
    };
    double xa = s.splits[0], fa = f(xa);
    for (size_t i = 1; i < s.splits.size(); ++i) {
      const double xb = s.splits[i];
      const double fb = f(xb);
      if (xb > xa) emit(xa, fa, xb, fb);
      xa = xb;
      fa = fb;
    }
  }
}

}  // namespace

double exactCentroid(std::span<const Activation> acts, double minimum, double maximum,
                     CentroidScratch& s) {
  double area = 0, moment = 0;
  forEachLinearPiece(acts, minimum, maximum, s, s.record,
                     [&](double xa, double fa, double xb, double fb) {
                       const double h = xb - xa;
                       area += 0.5 * (fa + fb) * h;
                       moment += h / 6.0 * (xa * (2 * fa + fb) + xb * (fa + 2 * fb));
                     });
  return area > 0 ? moment / area : kNaN;
}

double exactBisector(std::span<const Activation> acts, double minimum, double maximum,
                     CentroidScratch& s) {
  // One integration, its pieces kept: the total area, then the walk to where half of it is.
  double total = 0;
  forEachLinearPiece(
      acts, minimum, maximum, s, true,
      [&](double xa, double fa, double xb, double fb) { total += 0.5 * (fa + fb) * (xb - xa); });
  if (!(total > 0)) return kNaN;
  // The first x whose left area is half the total: inside the piece where the running area
  // reaches it, A(t) = fa·t + (fb − fa)·t²/(2h) = r solved in the form that stays stable as
  // the slope goes to zero.
  double need = 0.5 * total;
  const auto& p = s.pieces;
  for (size_t i = 0; i + 3 < p.size(); i += 4) {
    const double xa = p[i], fa = p[i + 1], xb = p[i + 2], fb = p[i + 3];
    const double h = xb - xa;
    const double a = 0.5 * (fa + fb) * h;
    if (a < need) {
      need -= a;
      continue;
    }
    const double root = std::sqrt(std::max(0.0, fa * fa + 2.0 * (fb - fa) * need / h));
    const double t = fa + root > 0 ? 2.0 * need / (fa + root) : 0.0;
    return xa + std::clamp(t, 0.0, h);
  }
  return maximum;
}

void sampleAggregated(std::span<const Activation> acts, SNorm aggregation, double minimum,
                      double maximum, std::span<float> out, const TermContext* ctx,
                      const CentroidScratch* recorded) {
  const size_t n = out.size();
  auto at = [&](size_t i) {
    return n > 1
               ? minimum + (maximum - minimum) * static_cast<double>(i) / static_cast<double>(n - 1)
               : minimum;
  };
  size_t i = 0;
  if (recorded) {
    const auto& p = recorded->pieces;
    for (size_t j = 0; j + 3 < p.size() && i < n; j += 4) {
      const double xa = p[j], fa = p[j + 1], xb = p[j + 2], fb = p[j + 3];
      for (double x = at(i); i < n && x <= xb; x = at(++i)) {
        out[i] = x > xa && x < xb
                     ? static_cast<float>(fa + (fb - fa) * (x - xa) / (xb - xa))
                     : static_cast<float>(aggregatedMembership(acts, aggregation, x, ctx));
      }
    }
  }
  for (; i < n; ++i)
    out[i] = static_cast<float>(aggregatedMembership(acts, aggregation, at(i), ctx));
}

}  // namespace heed::core::fuzzy
