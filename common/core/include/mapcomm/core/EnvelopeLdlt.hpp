#pragma once
// A symmetric positive definite matrix stored by its envelope (skyline: row q holds the entries
// from its first non-zero column first(q) to the diagonal) with its LDL^T factorisation, which
// has no fill outside the envelope. Rows are appended at the end; when entries change, only the
// rows from the first changed one onwards are refactorised.
//
// The decoder's M (MapEstimator) in the averages' time order: an average overlaps the averages
// of the few Sensor steps before it, so the envelope is a narrow band; new averages append rows,
// and a direct reading changes the rows of the averages through its cell, which are recent when
// the Actor follows the Sensor. Refactorising from row r costs sum over q >= r of (q - first(q))^2;
// a solve costs two passes over the envelope.
#include <Eigen/Dense>
#include <vector>

namespace mapcomm {

class EnvelopeLdlt {
 public:
  int size() const { return static_cast<int>(first_.size()); }
  /// Appends row and column n = size() with zero entries in columns first .. n.
  /// Precondition: 0 <= first <= n.
  void appendRow(int first);
  /// Entry (p, q) of the matrix, either order. Precondition: the entry is inside the envelope
  /// (min(p, q) >= first(max(p, q))). Marks the factorisation stale from row max(p, q).
  double& entry(int p, int q);
  /// Brings L and D up to date (rows from the first changed one). Throws std::runtime_error if
  /// the matrix is not positive definite.
  void factorise();
  /// Solves A X = B in place, column by column. Precondition: factorise() since the last change.
  void solveInPlace(Eigen::Ref<Eigen::MatrixXd> b) const;

  /// A solve of A x = b kept between calls, for resolve().
  struct Solve {
    Eigen::VectorXd forward;   // L^-1 b, before the division by D
    Eigen::VectorXd solution;  // x
    Eigen::VectorXd work;      // the backward pass's running values
  };
  /// Solves A x = b into `solve.solution`, bit for bit what solveInPlace gives, redoing only what
  /// changed since the last call with the same `solve`: `from` is a row such that b's rows below
  /// it and the matrix's rows below it are those of that call (0 on the first call). The forward
  /// pass starts at `from`; the backward pass stops at the first row below `from` that no row
  /// with a changed value reaches, below which every value is provably the previous one.
  /// Returns the lowest row whose value was recomputed. Precondition: factorise() since the last
  /// change; b.size() == size().
  int resolve(const Eigen::VectorXd& b, int from, Solve& solve) const;
  /// First column of row q's envelope. Precondition: 0 <= q < size().
  int first(int q) const { return first_[static_cast<std::size_t>(q)]; }
  /// Entry (q, p) for first(q) <= p <= q (read only, no change mark).
  double at(int q, int p) const {
    return a_[static_cast<std::size_t>(q)][static_cast<std::size_t>(p - first_[static_cast<std::size_t>(q)])];
  }
  /// Counts appendRow() and entry() calls: equal counts, unchanged matrix.
  unsigned long long version() const { return version_; }
  /// Envelope entries stored (for memory reports).
  long long envelopeSize() const { return static_cast<long long>(stored_); }

 private:
  std::vector<int> first_;                  // first column of each row's envelope
  std::vector<std::vector<double>> a_;      // row q: A(q, first_q .. q)
  std::vector<std::vector<double>> l_;      // row q: L(q, first_q .. q - 1), then D(q) last
  int staleFrom_ = 0;                       // rows >= this need refactorising
  std::size_t stored_ = 0;
  unsigned long long version_ = 0;
};

}  // namespace mapcomm
