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
