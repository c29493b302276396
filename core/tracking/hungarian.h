#pragma once
// Optimal assignment (Hungarian / Kuhn–Munkres with potentials, O(n²·m) ≤ O(N³)) for the
// joint track–candidate association of core/README.md §7. Rectangular matrices are fine; a cost
// that is +inf or NaN marks a forbidden pair (outside the gate), never returned. Semantics: among
// the assignments that use only allowed pairs, pick one with the largest number of pairs and, among
// those, the smallest total cost. A HungarianSolver keeps its workspace (no allocation once sized);
// one per thread.
#include <vector>

#include <Eigen/Core>

namespace heed::core {

class HungarianSolver {
 public:
  // row_to_col[r] = column assigned to row r, or −1. Returns the total cost of the pairs.
  // Any column-major view binds without a copy (a MatrixXd or a Map over reused storage).
  double solve(const Eigen::Ref<const Eigen::MatrixXd>& cost, std::vector<int>& row_to_col);

 private:
  bool buildSquare(const Eigen::Ref<const Eigen::MatrixXd>& cost, int n);
  void augment(int i, int n);
  std::vector<double> a_;  // square working matrix, row-major, 1-based padding
  std::vector<double> u_, v_, minv_;
  std::vector<int> p_, way_;
  std::vector<char> used_;
};

// Convenience wrapper with a temporary solver.
double solveAssignment(const Eigen::Ref<const Eigen::MatrixXd>& cost, std::vector<int>& row_to_col);

// A rows × cols view on `storage`, which grows only when a larger matrix is needed: cost
// matrices rebuilt every frame allocate nothing once the largest size has been seen.
Eigen::Map<Eigen::MatrixXd> reusedMatrix(std::vector<double>& storage, Eigen::Index rows,
                                         Eigen::Index cols);

}  // namespace heed::core
