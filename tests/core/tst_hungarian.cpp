// Hungarian assignment: known optimal assignments (square, rectangular, forbidden pairs) and
// agreement with brute force on random small matrices.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <random>

#include "core/tracking/hungarian.h"

using namespace heed::core;

namespace {
const double kInf = std::numeric_limits<double>::infinity();

// Brute force: the most pairs over allowed entries, then the least cost.
void bruteForce(const Eigen::MatrixXd& c, int& best_pairs, double& best_cost) {
  const int r = int(c.rows()), n = int(c.cols());
  best_pairs = -1;
  best_cost = kInf;
  std::vector<int> assign(size_t(r), -1);
  std::vector<char> used(size_t(n), 0);
  std::function<void(int, int, double)> rec = [&](int row, int pairs, double cost) {
    if (row == r) {
      if (pairs > best_pairs || (pairs == best_pairs && cost < best_cost - 1e-12)) {
        best_pairs = pairs;
        best_cost = cost;
      }
      return;
    }
    rec(row + 1, pairs, cost);  // row unassigned
    for (int j = 0; j < n; ++j)
      if (!used[size_t(j)] && std::isfinite(c(row, j))) {
        used[size_t(j)] = 1;
        rec(row + 1, pairs + 1, cost + c(row, j));
        used[size_t(j)] = 0;
      }
  };
  rec(0, 0, 0.0);
}
}  // namespace

class TestHungarian : public QObject {
  Q_OBJECT

 private slots:
  void square_knownOptimum() {
    Eigen::MatrixXd c(3, 3);
    c << 4, 1, 3, 2, 0, 5, 3, 2, 2;
    std::vector<int> a;
    QCOMPARE(solveAssignment(c, a), 5.0);
    QCOMPARE(a, (std::vector<int>{1, 0, 2}));
  }

  void rectangular_moreColumns_and_moreRows() {
    Eigen::MatrixXd c(2, 4);
    c << 9, 2, 7, 8, 6, 4, 3, 7;
    std::vector<int> a;
    QCOMPARE(solveAssignment(c, a), 5.0);
    QCOMPARE(a, (std::vector<int>{1, 2}));
    Eigen::MatrixXd t = c.transpose();  // 4 rows, 2 columns: two rows stay unassigned
    QCOMPARE(solveAssignment(t, a), 5.0);
    QCOMPARE(a, (std::vector<int>{-1, 0, 1, -1}));
  }

  void forbiddenPairs_neverUsed_andMostPairsFirst() {
    // Row 0 could take column 0 cheaply, but then row 1 (which only allows column 0) would be
    // left out: the solver keeps both pairs.
    Eigen::MatrixXd c(2, 2);
    c << 0.1, 5.0, 1.0, kInf;
    std::vector<int> a;
    QCOMPARE(solveAssignment(c, a), 6.0);
    QCOMPARE(a, (std::vector<int>{1, 0}));
    Eigen::MatrixXd none = Eigen::MatrixXd::Constant(3, 2, kInf);
    QCOMPARE(solveAssignment(none, a), 0.0);
    QCOMPARE(a, (std::vector<int>{-1, -1, -1}));
    Eigen::MatrixXd nan(1, 2);
    nan << std::nan(""), -2.0;  // negative costs are fine (−log S with S > 1)
    QCOMPARE(solveAssignment(nan, a), -2.0);
    QCOMPARE(a, (std::vector<int>{1}));
  }

  void empty_isFine() {
    std::vector<int> a{3};
    QCOMPARE(solveAssignment(Eigen::MatrixXd(0, 3), a), 0.0);
    QVERIFY(a.empty());
    QCOMPARE(solveAssignment(Eigen::MatrixXd(2, 0), a), 0.0);
    QCOMPARE(a, (std::vector<int>{-1, -1}));
  }

  void random_matchesBruteForce() {
    std::mt19937 rng(2026);
    std::uniform_real_distribution<double> cost(-3.0, 10.0);
    std::uniform_int_distribution<int> size(1, 6);
    std::bernoulli_distribution forbid(0.3);
    HungarianSolver solver;  // reused workspace across sizes
    for (int trial = 0; trial < 400; ++trial) {
      const int r = size(rng), n = size(rng);
      Eigen::MatrixXd c(r, n);
      for (int i = 0; i < r; ++i)
        for (int j = 0; j < n; ++j) c(i, j) = forbid(rng) ? kInf : cost(rng);
      std::vector<int> a;
      const double total = solver.solve(c, a);
      int pairs = 0;
      double check = 0;
      std::vector<char> used(size_t(n), 0);
      for (int i = 0; i < r; ++i) {
        if (a[size_t(i)] < 0) continue;
        QVERIFY(std::isfinite(c(i, a[size_t(i)])));
        QVERIFY(!used[size_t(a[size_t(i)])]);
        used[size_t(a[size_t(i)])] = 1;
        ++pairs;
        check += c(i, a[size_t(i)]);
      }
      int bp;
      double bc;
      bruteForce(c, bp, bc);
      QCOMPARE(pairs, bp);
      QVERIFY2(std::abs(total - bc) < 1e-9, qPrintable(QString("trial %1").arg(trial)));
      QVERIFY(std::abs(total - check) < 1e-9);
    }
  }
};

QTEST_APPLESS_MAIN(TestHungarian)
#include "tst_hungarian.moc"
