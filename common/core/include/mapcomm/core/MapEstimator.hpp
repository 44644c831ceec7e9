#pragma once
// The exact Kalman posterior over the whole grid (the paper's equations 4-5), kept in
// information form so that no N x N matrix is ever stored.
//
// Model: prior x ~ N(mu0 * 1, I). Each measurement is either a direct reading of one cell
// (o = x_j + v) or the mean of a set S of cells (o = (1/|S|) 1_S^T x + v), v ~ N(0, V).
// The posterior information matrix is Lambda = D + U C U^T with D diagonal (prior plus all
// direct readings), U's columns the indicator vectors 1_S of the non-singleton averages and
// C = diag(1 / (|S|^2 V)). By Woodbury, Lambda^-1 = D^-1 - D^-1 U M^-1 U^T D^-1 with the
// m x m sparse matrix M = C^-1 + U^T D^-1 U (m = number of averages), kept in the averages'
// arrival order (EnvelopeLdlt's storage). Two factorisations of M (Factorisation):
// - Envelope (the default, decoder: kalman): EnvelopeLdlt's LDL^T in natural order; a step
//   refactorises only the rows of the averages its readings touch and those after them, and
//   re-solves incrementally (EnvelopeLdlt::resolve): the forward pass from the first changed
//   average, the backward pass down to where no value changes any more, bit for bit the full
//   solve; only the cells of the averages whose value changed get a new mean. So a step's time
//   does not grow with the history when readings touch recent averages.
// - Sparse (decoder: kalman-sparse): Eigen's SimplicialLDLT with its fill-reducing (AMD)
//   ordering, redone from scratch whenever M changed (time grows with the history). Its rounding
//   differs from Envelope's (estimates agree to ~1e-15, the last digits of estimate.csv may not;
//   the shipped scenarios' steps, templates, bits and costs are the same).
//
// Storage: 4 bytes per map cell (the cell's slot, or "untouched": still at the prior), and per
// touched cell its D, eta and mean (bytesPerCell() reports the per-map-cell part). A step's work
// depends on what the measurements touched, never on the map's size.
//
// The Kalman form of the paper, applied measurement by measurement, gives the same posterior
// (tests/DecoderTest.cpp checks this against a dense reference to 1e-9).
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <string>
#include <vector>

#include "mapcomm/core/EnvelopeLdlt.hpp"

#include "mapcomm/core/GridMap.hpp"
#include "mapcomm/core/MapDecoder.hpp"

namespace mapcomm {

class MapEstimator : public MapDecoder {
 public:
  enum class Factorisation { Sparse, Envelope };
  /// Prior mean mu0 for every cell, prior variance 1, no cross-covariance.
  MapEstimator(GridShape grid, double priorMean, Factorisation factorisation = Factorisation::Envelope);

  /// `count` independent readings of cell `cell`, each with value `value` and noise variance
  /// `variance` (> 0). Equivalent to `count` sequential Kalman updates with the same reading.
  void addDirect(int cell, double value, double variance, int count = 1) override;

  /// One reading of the mean of `cells` (distinct linear indices on the map, not empty) with
  /// noise variance `variance` (> 0). A single cell is a direct reading.
  void addAverage(const std::vector<int>& cells, double value, double variance) override;

  /// Solves, and returns the cells whose projected mean changed since the last call.
  const std::vector<int>& update() override;
  /// Projection of the mean at `cell` onto [0, 1] (the paper's equation 6), as of the last
  /// update() (or solve through mean()).
  double projectedMeanAt(int cell) const override;
  int cellCount() const override { return grid_.cellCount(); }

  /// Posterior mean x_hat'_cell (unprojected, carried forward by the filter). Solves if needed.
  double mean(int cell);

  /// Posterior covariance block Sigma[cells, cells]. Precondition: `cells` are distinct.
  Eigen::MatrixXd covarianceBlock(const std::vector<int>& cells);

  /// Sparse product Sigma * Delta for several right-hand sides at once: Delta's rows are
  /// non-zero only on `cells` (distinct), one column per right-hand side. Returns the cells
  /// where the product may be non-zero (`cells` first, then the other cells that averages
  /// touch) and the product's rows there.
  struct SparseRows {
    std::vector<int> cells;
    Eigen::MatrixXd values;  // cells.size() x Delta.cols()
  };
  SparseRows covarianceTimes(const std::vector<int>& cells, const Eigen::MatrixXd& delta);

  const GridShape& grid() const { return grid_; }
  double priorMean() const { return priorMean_; }
  int averageCount() const { return static_cast<int>(columns_.size()); }
  /// Cells that any measurement has touched.
  int touchedCellCount() const { return static_cast<int>(cellOfSlot_.size()); }
  bool isTouched(int cell) const { return slotOf_[static_cast<std::size_t>(cell)] >= 0; }
  /// Bytes held per map cell whatever the measurements (the per-touched-cell part excluded).
  static constexpr int bytesPerCell() { return sizeof(int); }

 private:
  struct Column {
    std::vector<int> slots;  // the average's cells, as slots
    double inverseWeight;    // C^-1 = |S|^2 V
  };
  int slotFor(int cell);  // the cell's slot, created at the prior if untouched
  void solve();
  void factorise();  // M's factorisation up to date
  template <class Matrix>
  void solveM(Matrix& b) const;  // b := M^-1 b, after factorise()
  void markForReport(int slot);
  void solveEnvelope();  // solve() for Factorisation::Envelope: incremental
  double meanThroughAverages(std::size_t slot, const Eigen::VectorXd& w) const;

  GridShape grid_;
  double priorMean_;
  std::vector<int> slotOf_;          // per map cell: slot, or -1 (untouched, at the prior)
  // Per slot (touched cell):
  std::vector<int> cellOfSlot_;
  std::vector<double> precision_;    // D, diagonal of the information from prior and direct readings
  std::vector<double> information_;  // eta, the information vector
  std::vector<double> mean_;         // x_hat'
  std::vector<double> reported_;     // projected mean at the last update()
  std::vector<int> reportStamp_;     // == reportRound_: already a candidate this round
  std::vector<std::vector<int>> columnsThrough_;  // the averages through each slot
  std::vector<int> supportSlots_;    // slots in some average, in order of first use
  std::vector<int> supportRank_;     // per slot: its index in supportSlots_, or -1
  // Envelope: the incremental solve's state. z = U^T D^-1 eta per average as of the last solve;
  // zStale_ the slots whose D or eta changed since (their averages' z is recomputed).
  Eigen::VectorXd z_;
  std::vector<int> zStale_;
  EnvelopeLdlt::Solve envelopeSolve_;
  std::vector<int> meanStamp_;       // per slot: == meanRound_ if it gets a new mean this solve
  std::vector<int> zStamp_;          // per average: == meanRound_ once its z is redone this solve
  int meanRound_ = 0;                // counts the envelope solves

  std::vector<int> changedDirect_;   // slots whose D or eta changed since the last solve
  std::vector<int> reportCandidates_;  // slots whose mean may have changed since the last update()
  int reportRound_ = 1;
  std::vector<int> changedCells_;    // update()'s answer
  std::vector<Column> columns_;
  EnvelopeLdlt m_;  // M (and its factorisation if Envelope)
  Factorisation factorisation_;
  // Sparse: M's pattern and its factorisation, a cache; a copied estimator refactorises on first use.
  struct SparseFactor {
    SparseFactor() = default;
    SparseFactor(const SparseFactor& other) : rows(other.rows) {}
    SparseFactor& operator=(const SparseFactor& other) {
      rows = other.rows;
      valid = false;
      analysedSize = -1;
      return *this;
    }
    std::vector<std::vector<int>> rows;  // per row q of M: its non-zero columns <= q, ascending
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt;
    unsigned long long version = 0;  // m_.version() when factorised
    int analysedSize = -1;           // size of M at ldlt's last ordering and symbolic analysis
    bool valid = false;
  };
  SparseFactor sparse_;
  bool meanDirty_ = false;
};

/// The factorisation the scenario key `decoder` names: KalmanSparse Sparse, else Envelope.
MapEstimator::Factorisation kalmanFactorisation(DecoderKind decoder);

/// The exact Kalman decoder (MapEstimator) with the given factorisation of M.
DecoderFactory kalmanDecoderFactory(MapEstimator::Factorisation factorisation = MapEstimator::Factorisation::Envelope);

}  // namespace mapcomm
