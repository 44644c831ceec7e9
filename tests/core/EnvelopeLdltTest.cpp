// The envelope LDL^T against Eigen's dense solver on random banded SPD matrices that grow by
// appended rows and change in old rows between solves (as the decoder's M does).
#include <gtest/gtest.h>

#include <random>

#include "TestWorlds.hpp"
#include "mapcomm/core/EnvelopeLdlt.hpp"

namespace mapcomm {
namespace {

TEST(EnvelopeLdltTest, SolvesLikeADenseFactorisationWhileGrowingAndChanging) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    SCOPED_TRACE(testing::seedMessage(seed));
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> value(-1.0, 1.0);
    std::uniform_int_distribution<int> band(0, 6);
    EnvelopeLdlt sparse;
    Eigen::MatrixXd dense(0, 0);
    for (int round = 0; round < 12; ++round) {
      for (int added = 0; added < 5; ++added) {  // new rows, coupled to a few before them
        const int n = sparse.size();
        const int first = std::max(0, n - band(rng));
        sparse.appendRow(first);
        dense.conservativeResize(n + 1, n + 1);
        dense.row(n).setZero();
        dense.col(n).setZero();
        for (int p = first; p < n; ++p) {
          const double v = 0.3 * value(rng);
          sparse.entry(p, n) += v;
          dense(p, n) += v;
          dense(n, p) += v;
        }
        sparse.entry(n, n) += 4.0;  // diagonally dominant: SPD
        dense(n, n) += 4.0;
      }
      // A change in an old row (its envelope only), as a direct reading causes.
      const int q = std::uniform_int_distribution<int>(0, sparse.size() - 1)(rng);
      sparse.entry(q, q) += 0.5;
      dense(q, q) += 0.5;
      sparse.factorise();
      Eigen::MatrixXd rhs = Eigen::MatrixXd::Random(sparse.size(), 2);
      const Eigen::MatrixXd expected = dense.ldlt().solve(rhs);
      sparse.solveInPlace(rhs);
      ASSERT_LT((rhs - expected).cwiseAbs().maxCoeff(), 1e-12) << "round " << round;
    }
  }
}

TEST(EnvelopeLdltTest, ResolveGivesTheFullSolveBitForBitAndStopsEarlyWhenChangesDie) {
  // The decoder's pattern: rows appended, a change in a recent row, the right-hand side changed
  // from the first changed row on. resolve() must equal solveInPlace() exactly, and on this
  // strongly diagonal matrix it must stop well before row 0 once the matrix is long.
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    SCOPED_TRACE(testing::seedMessage(seed));
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> value(-1.0, 1.0);
    std::uniform_int_distribution<int> band(1, 6);
    EnvelopeLdlt m;
    EnvelopeLdlt::Solve state;
    Eigen::VectorXd b(0);
    int earlyStops = 0;
    for (int round = 0; round < 40; ++round) {
      const int before = m.size();
      for (int added = 0; added < 5; ++added) {
        const int n = m.size();
        const int first = std::max(0, n - band(rng));
        m.appendRow(first);
        for (int p = first; p < n; ++p) m.entry(p, n) += 0.1 * value(rng);
        m.entry(n, n) += 4.0;
      }
      int from = before;
      if (before > 0) {  // a change in one of the last rows before this round's, as a direct reading
        const int q = std::max(0, before - 1 - std::uniform_int_distribution<int>(0, 8)(rng));
        m.entry(q, q) += 0.5;
        from = std::min(from, q);
      }
      b.conservativeResize(m.size());
      for (int r = from; r < m.size(); ++r) b[r] = value(rng);
      m.factorise();
      const int lowest = m.resolve(b, round == 0 ? 0 : from, state);
      Eigen::MatrixXd full = b;
      m.solveInPlace(full);
      for (int r = 0; r < m.size(); ++r) ASSERT_EQ(state.solution[r], full(r, 0)) << "round " << round << ", row " << r;
      EXPECT_LE(lowest, from);
      if (lowest > 0) ++earlyStops;
    }
    EXPECT_GT(earlyStops, 20);
  }
}

TEST(EnvelopeLdltTest, RejectsAMatrixThatIsNotPositiveDefinite) {
  EnvelopeLdlt m;
  m.appendRow(0);
  m.entry(0, 0) = 1.0;
  m.appendRow(0);
  m.entry(0, 1) = 2.0;
  m.entry(1, 1) = 1.0;  // [[1, 2], [2, 1]] is indefinite
  EXPECT_THROW(m.factorise(), std::runtime_error);
}

}  // namespace
}  // namespace mapcomm
