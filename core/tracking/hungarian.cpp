#include "core/tracking/hungarian.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace heed::core {

// The square 1-based working matrix with costs shifted to be ≥ 0; false if no pair is allowed.
// Forbidden pairs (and the padding that makes the problem square) cost `big`, chosen larger
// than any difference of sums of allowed costs: minimising then first minimises the number
// of forbidden pairs used (= maximises allowed pairs), then the allowed cost.
bool HungarianSolver::buildSquare(const Eigen::Ref<const Eigen::MatrixXd>& cost, int n) {
  const int rows = int(cost.rows()), cols = int(cost.cols());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double x = cost(r, c);
      if (std::isfinite(x)) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
  if (!std::isfinite(lo)) return false;  // nothing allowed
  const double big = (hi - lo + 1.0) * double(n + 1);
  const int w = n + 1;
  a_.assign(size_t(w) * size_t(w), big);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double x = cost(r, c);
      if (std::isfinite(x)) a_[size_t(r + 1) * w + size_t(c + 1)] = x - lo;
    }
  return true;
}

// Row i joins the assignment along a shortest augmenting path (potentials u, v).
void HungarianSolver::augment(int i, int n) {
  const double inf = std::numeric_limits<double>::infinity();
  const int w = n + 1;
  p_[0] = i;
  int j0 = 0;
  std::fill(minv_.begin(), minv_.end(), inf);
  std::fill(used_.begin(), used_.end(), 0);
  do {
    used_[size_t(j0)] = 1;
    const int i0 = p_[size_t(j0)];
    double delta = inf;
    int j1 = 0;
    const double* arow = &a_[size_t(i0) * w];
    for (int j = 1; j <= n; ++j) {
      if (used_[size_t(j)]) continue;
      const double cur = arow[j] - u_[size_t(i0)] - v_[size_t(j)];
      if (cur < minv_[size_t(j)]) {
        minv_[size_t(j)] = cur;
        way_[size_t(j)] = j0;
      }
      if (minv_[size_t(j)] < delta) {
        delta = minv_[size_t(j)];
        j1 = j;
      }
    }
    for (int j = 0; j <= n; ++j) {
      if (used_[size_t(j)]) {
        u_[size_t(p_[size_t(j)])] += delta;
        v_[size_t(j)] -= delta;
      } else {
        minv_[size_t(j)] -= delta;
      }
    }
    j0 = j1;
  } while (p_[size_t(j0)] != 0);
  do {
    const int j1 = way_[size_t(j0)];
    p_[size_t(j0)] = p_[size_t(j1)];
    j0 = j1;
  } while (j0 != 0);
}

double HungarianSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& cost,
                              std::vector<int>& row_to_col) {
  const int rows = int(cost.rows()), cols = int(cost.cols());
  row_to_col.assign(size_t(std::max(0, rows)), -1);
  if (rows == 0 || cols == 0) return 0;
  const int n = std::max(rows, cols);
  if (!buildSquare(cost, n)) return 0;
  const size_t w = size_t(n) + 1;
  u_.assign(w, 0.0);
  v_.assign(w, 0.0);
  p_.assign(w, 0);
  way_.assign(w, 0);
  minv_.resize(w);
  used_.resize(w);
  for (int i = 1; i <= n; ++i) augment(i, n);

  double total = 0;
  for (int j = 1; j <= n; ++j) {
    const int r = p_[size_t(j)] - 1, c = j - 1;
    if (r < 0 || r >= rows || c >= cols) continue;
    const double x = cost(r, c);
    if (!std::isfinite(x)) continue;
    row_to_col[size_t(r)] = c;
    total += x;
  }
  return total;
}

double solveAssignment(const Eigen::Ref<const Eigen::MatrixXd>& cost,
                       std::vector<int>& row_to_col) {
  HungarianSolver s;
  return s.solve(cost, row_to_col);
}

Eigen::Map<Eigen::MatrixXd> reusedMatrix(std::vector<double>& storage, Eigen::Index rows,
                                         Eigen::Index cols) {
  const size_t n = size_t(rows) * size_t(cols);
  if (storage.size() < n) storage.resize(n);
  return Eigen::Map<Eigen::MatrixXd>(storage.data(), rows, cols);
}

}  // namespace heed::core
