#pragma once
// The predecessor's decoder (Psomiadis et al. 2023; the paper's equation 3), kept as a baseline
// for the computational-time comparison of Section V-C:
//
//     min ||x - x_hat_0||^2   subject to   A_{0:t} x = o_{0:t},   0 <= x <= 1,
//
// re-solved over the WHOLE history at every projectedMean() call with Ipopt's interior-point
// method (MUMPS as the linear solver). Nothing is carried from one solve to the next: its cost
// grows with the history, which is the point of the baseline. Noise-free scenarios only (as in
// the paper): the readings' variances are ignored.
//
// Practicalities (see QpDecoder.cpp for the details):
//  * Rows. A direct reading is the row e_j^T (coefficient 1); an average over S is (1/|S|) 1_S^T.
//    Readings with the same cell set are merged into ONE row whose value is the mean of their
//    values (identical rows are deduplicated; rows that conflict because of noise or
//    quantisation are averaged, not "latest wins"). Merging is exact for the elastic form below:
//    c copies of a row with values o_1..o_c have the same least-squares residual, up to a
//    constant, as one row with value mean(o) and weight c.
//  * Dependent rows that are not identical (e.g. row means + column means + whole-window mean of
//    one window, or the Actor's direct readings of cells an abstraction also covers) violate
//    LICQ, and with quantised values they are also slightly inconsistent, so the hard equality
//    system usually has NO solution in a real run. The default (Equality::Elastic) therefore
//    gives each row i a free slack u_i:
//        min ||x - x_hat_0||^2 + ||u||^2   s.t.   a_i^T x - sqrt(rho / c_i) u_i = o_i,  0 <= x <= 1,
//    i.e. the tight least-squares penalty ||x - x_hat_0||^2 + (1/rho) sum_i c_i (a_i^T x - o_i)^2.
//    Its Jacobian [A, -diag(sqrt(rho/c))] has full row rank whatever A is (LICQ holds), it is
//    always feasible, and for consistent, feasible data it agrees with equation (3) to O(rho).
//    Equality::Exact keeps the hard constraints a_i^T x = clamp(o_i, 0, 1) and asks Ipopt's MUMPS
//    dependency detector to drop dependent rows; it is correct for consistent data only and
//    throws when the history is inconsistent (Ipopt reports the problem infeasible).
//  * Only the cells some row touches are variables: the objective and the bounds are separable
//    per cell, so an untouched cell's optimum is its prior x_hat_0 (clamped to [0, 1]) whatever
//    the rest is. This removes nothing from the problem; it only avoids N - n trivial variables.
//  * Ipopt prints nothing (print_level 0, no banner); the tolerances target 1e-6 agreement with
//    the exact solution; the returned x is clipped to [0, 1] against Ipopt's bound relaxation.
//  * A failed solve throws std::runtime_error naming Ipopt's return status.
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "mapcomm/core/GridMap.hpp"
#include "mapcomm/core/MapDecoder.hpp"

namespace mapcomm {

struct QpDecoderOptions {
  enum class Equality {
    Elastic,  // slack per row with the tight penalty 1/rho (default; robust to dependent/inconsistent rows)
    Exact,    // hard equalities + Ipopt's dependency detector (consistent data only)
  };
  Equality equality = Equality::Elastic;
  double penalty = 1e-10;    // rho: the allowed squared residual of a row, relative to a squared prior deviation
  double tolerance = 1e-10;  // Ipopt's tol (scaled KKT error)
  int maxIterations = 3000;  // Ipopt's max_iter
};

/// What the last solve did (for tests and timing reports).
struct QpSolveInfo {
  int status = 0;           // Ipopt's ApplicationReturnStatus (0: Solve_Succeeded, 1: acceptable)
  std::string statusName;   // e.g. "Solve_Succeeded"
  int iterations = 0;
  int variables = 0;        // touched cells
  int rows = 0;             // distinct rows (equality constraints before dependency detection)
  double milliseconds = 0.0;
};

class QpDecoder : public MapDecoder {
 public:
  /// `priorMean` is x_hat_0 for every cell.
  QpDecoder(GridShape grid, double priorMean, QpDecoderOptions options = {});
  ~QpDecoder() override;
  QpDecoder(const QpDecoder&) = delete;
  QpDecoder& operator=(const QpDecoder&) = delete;

  /// `count` readings of `cell` with value `value`. The variance is checked (> 0) but ignored.
  void addDirect(int cell, double value, double variance, int count = 1) override;
  /// One reading of the mean of `cells` (distinct, on the map, not empty). Variance ignored.
  void addAverage(const std::vector<int>& cells, double value, double variance) override;
  /// Solves the QP over the whole history from scratch (x in [0, 1]^N) and returns the cells
  /// whose value changed. O(N) per call: this is the baseline, not a fast decoder.
  /// Throws std::runtime_error with Ipopt's status if the solve fails.
  const std::vector<int>& update() override;
  double projectedMeanAt(int cell) const override;
  int cellCount() const override { return grid_.cellCount(); }

  const GridShape& grid() const { return grid_; }
  double priorMean() const { return priorMean_; }
  const QpDecoderOptions& options() const { return options_; }
  int rowCount() const { return static_cast<int>(rows_.size()); }      // distinct rows
  long long readingCount() const { return readings_; }                  // readings merged into them
  int variableCount() const { return static_cast<int>(touched_.size()); }
  const QpSolveInfo& lastSolve() const { return lastSolve_; }

  /// One merged row: the mean over `cells` (ascending) equals `sum / count`.
  struct Row {
    std::vector<int> cells;
    double sum = 0.0;
    long long count = 0;
    double value() const { return sum / static_cast<double>(count); }
  };
  const std::vector<Row>& rows() const { return rows_; }

 private:
  struct KeyHash {
    std::size_t operator()(const std::vector<int>& cells) const;
  };
  void addRow(std::vector<int> sortedCells, double value, long long count);
  std::vector<double> solveAll();

  std::vector<double> estimate_;  // as of the last update()
  std::vector<int> changed_;

  GridShape grid_;
  double priorMean_;
  QpDecoderOptions options_;
  std::vector<Row> rows_;
  std::unordered_map<std::vector<int>, int, KeyHash> rowIndex_;
  std::vector<int> variableOf_;  // per cell: index among the touched cells, or -1
  std::vector<int> touched_;     // touched cells in order of first use
  long long readings_ = 0;
  QpSolveInfo lastSolve_;
  struct Solver;                 // Ipopt, kept out of this header
  std::unique_ptr<Solver> solver_;
};

/// Builds QpDecoders with the default options (for ActorAgent / runInProcess).
DecoderFactory qpDecoderFactory();
/// Same, with the given options.
DecoderFactory qpDecoderFactory(const QpDecoderOptions& options);

}  // namespace mapcomm
