#pragma once
// fuzzylite's comparisons: two values closer than 1e-6 (its macheps) are equal. The terms and
// norms whose boundaries fuzzylite tests this way use these, so a value on a boundary falls
// on the same side as in fuzzylite.
namespace heed::core::fuzzy::tol {

constexpr double kEpsilon = 1e-6;
inline bool eq(double a, double b) { return a == b || (a - b < kEpsilon && b - a < kEpsilon); }
inline bool lt(double a, double b) { return !eq(a, b) && a < b; }
inline bool gt(double a, double b) { return !eq(a, b) && a > b; }
inline bool le(double a, double b) { return eq(a, b) || a < b; }
inline bool ge(double a, double b) { return eq(a, b) || a > b; }

}  // namespace heed::core::fuzzy::tol
