#pragma once
// Mamdani defuzzifiers of fuzzylite 6 and the integration behind them.
//
// Integration:
// - Centroid on a piecewise-linear aggregated set (every activated term Triangle, Trapezoid,
//   Rectangle or Ramp; implication Minimum or AlgebraicProduct; aggregation Maximum) is
//   integrated EXACTLY: the range is split at every vertex, clip point and crossing, and each
//   linear piece is integrated in closed form (error: floating-point rounding, ~1e-15
//   relative). The resolution is then unused (kept for export).
// - Every other case (Gaussian/Bell/Sigmoid terms, AlgebraicSum aggregation, Bisector and the
//   maxima) uses fuzzylite 6's own method: the midpoint rule at `resolution` samples
//   x_i = min + (i + ½)·dx, dx = (max − min)/resolution, i < resolution. For a set with
//   Lipschitz constant L and k kinks its centroid error is O(L·dx²) plus O(k·dx²) — at the
//   default 100 samples over [0, 1] about 1e-4; Bisector and the maxima are within dx/2.
// Pure functions; thread-safe.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/fuzzy/norm/norm.h"

namespace heed::core::fuzzy {

struct Term;

enum class DefuzzifierType { Centroid, Bisector, MeanOfMaximum, SmallestOfMaximum, LargestOfMaximum };
const char* toString(DefuzzifierType t);
std::optional<DefuzzifierType> parseDefuzzifier(const std::string& name);

struct Defuzzifier {
  DefuzzifierType type = DefuzzifierType::Centroid;
  int resolution = 100;  // fuzzylite's default
};

// One activated consequent term: implication(term(x), degree).
struct Activation {
  const Term* term = nullptr;
  double degree = 0;
  TNorm implication = TNorm::Minimum;
};

// Aggregated membership at x.
double aggregatedMembership(std::span<const Activation> acts, SNorm aggregation, double x);

// Midpoint-rule defuzzification exactly as fuzzylite 6 does it. NaN when the set is empty.
double sampledDefuzzify(const Defuzzifier& d, std::span<const Activation> acts, SNorm aggregation,
                        double minimum, double maximum);

// Scratch buffers of the exact centroid (reserved once so evaluation allocates nothing).
struct CentroidScratch {
  std::vector<double> breaks, splits, lines;
  void reserve(size_t max_activations);
};

// True when exactCentroid applies (see the header comment).
bool exactCentroidApplies(std::span<const Activation> acts, SNorm aggregation);

// Exact centroid of max_k implication_k(term_k(x), degree_k) over [minimum, maximum] for
// piecewise-linear terms. NaN when the area is zero.
double exactCentroid(std::span<const Activation> acts, double minimum, double maximum,
                     CentroidScratch& scratch);

}  // namespace heed::core::fuzzy
