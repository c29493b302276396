#pragma once
// The defuzzifiers of fuzzylite 6 and the integration behind them.
//
// Weighted (Takagi-Sugeno, Tsukamoto): WeightedAverage Σ w·z / Σ w and WeightedSum Σ w·z over
// every activated consequent (one per rule that fired, not merged), z = the term at w
// (TakagiSugeno: Constant, Linear, Function …) or Tsukamoto's inverse of a monotonic term.
// Automatic behaves as Tsukamoto, as in fuzzylite 6 (whose Automatic infers the type from the
// activated term, which is never a Constant/Linear/Function itself) — for non-monotonic terms
// both give the term at w. Exact: no integration.
//
// Integration:
// - Centroid and Bisector on a piecewise-linear aggregated set (every activated term Triangle,
//   Trapezoid, Rectangle, Ramp, Binary, Discrete or Constant; implication Minimum or
//   AlgebraicProduct; aggregation Maximum) are integrated EXACTLY: the range is split at every
//   vertex, clip point and crossing, and each linear piece is integrated in closed form — the
//   bisector solves the quadratic of the piece where the running area reaches half (error:
//   floating-point rounding, ~1e-15 relative). The resolution is then unused (kept for export).
// - Every other case (Gaussian/Bell/Sigmoid terms, AlgebraicSum aggregation, the maxima)
//   uses fuzzylite 6's own method: the midpoint rule at `resolution` samples
//   x_i = min + (i + ½)·dx, dx = (max − min)/resolution, i < resolution. For a set with
//   Lipschitz constant L and k kinks its centroid error is O(L·dx²) plus O(k·dx²) — at the
//   default 100 samples over [0, 1] about 1e-4; Bisector and the maxima are within dx/2.
// Pure functions; thread-safe.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/fuzzy/norm/norm.h"
#include "core/fuzzy/term/term_context.h"

namespace heed::core::fuzzy {

struct Term;

enum class DefuzzifierType {
  Centroid,
  Bisector,
  MeanOfMaximum,
  SmallestOfMaximum,
  LargestOfMaximum,  // integral
  WeightedAverage,
  WeightedSum,  // weighted
};
enum class WeightedType { Automatic, TakagiSugeno, Tsukamoto };
const char* toString(DefuzzifierType t);
std::optional<DefuzzifierType> parseDefuzzifier(const std::string& name);
const char* toString(WeightedType t);
std::optional<WeightedType> parseWeightedType(const std::string& name);
// "Centroid, Bisector, …" for error messages.
std::string defuzzifierNames();

struct Defuzzifier {
  DefuzzifierType type = DefuzzifierType::Centroid;
  int resolution = 100;                             // integral ones; fuzzylite's default
  WeightedType weighted = WeightedType::Automatic;  // weighted ones
  bool integral() const { return type < DefuzzifierType::WeightedAverage; }
};

// One activated consequent term: implication(term(x), degree).
struct Activation {
  const Term* term = nullptr;
  double degree = 0;
  TNorm implication = TNorm::Minimum;
};

// Aggregated membership at x. ctx: for terms that read the engine (Linear, Function).
double aggregatedMembership(std::span<const Activation> acts, SNorm aggregation, double x,
                            const TermContext* ctx = nullptr);

// Midpoint-rule defuzzification exactly as fuzzylite 6 does it. NaN when the set is empty.
double sampledDefuzzify(const Defuzzifier& d, std::span<const Activation> acts, SNorm aggregation,
                        double minimum, double maximum, const TermContext* ctx = nullptr);

// WeightedAverage / WeightedSum over the activations as they fired. NaN when there are none
// (and, for the average, when their weights sum to 0).
double weightedDefuzzify(const Defuzzifier& d, std::span<const Activation> acts, double minimum,
                         double maximum, const TermContext* ctx);

// Scratch buffers of the exact centroid (reserved once so evaluation allocates nothing).
// With `record` set, exactCentroid also keeps the set's linear pieces (xa, fa, xb, fb per
// piece, left to right, covering the range) for sampleAggregated; exactBisector always does.
struct CentroidScratch {
  std::vector<double> breaks, splits, lines, pieces;
  bool record = false;
  void reserve(size_t max_activations);
};

// True when exactCentroid / exactBisector apply (see the header comment): Maximum aggregation,
// Minimum or AlgebraicProduct implications, piecewise-linear terms.
bool exactCentroidApplies(std::span<const Activation> acts, SNorm aggregation);

// Exact centroid of max_k implication_k(term_k(x), degree_k) over [minimum, maximum] for
// piecewise-linear terms. NaN when the area is zero.
double exactCentroid(std::span<const Activation> acts, double minimum, double maximum,
                     CentroidScratch& scratch);
// Exact bisector of the same set: the first x whose left area is half the total. NaN when the
// area is zero.
double exactBisector(std::span<const Activation> acts, double minimum, double maximum,
                     CentroidScratch& scratch);

// The aggregated set at n evenly spaced points from minimum to maximum (both included), as a
// trace draws it. From the pieces an exact integration recorded when `recorded` (points
// strictly inside a piece interpolated on its line, points on a vertex evaluated, since a
// Rectangle jumps there), else evaluated point by point.
void sampleAggregated(std::span<const Activation> acts, SNorm aggregation, double minimum,
                      double maximum, std::span<float> out, const TermContext* ctx,
                      const CentroidScratch* recorded);

}  // namespace heed::core::fuzzy
