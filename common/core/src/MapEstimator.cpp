#include "mapcomm/core/MapEstimator.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mapcomm {

DecoderFactory kalmanDecoderFactory() {
  return [](const GridShape& grid, double priorMean) -> std::unique_ptr<MapDecoder> {
    return std::make_unique<MapEstimator>(grid, priorMean);
  };
}

MapEstimator::MapEstimator(GridShape grid, double priorMean)
    : grid_(grid),
      priorMean_(priorMean),
      precision_(static_cast<std::size_t>(grid.cellCount()), 1.0),
      information_(static_cast<std::size_t>(grid.cellCount()), priorMean),
      mean_(static_cast<std::size_t>(grid.cellCount()), priorMean),
      touchedFlag_(static_cast<std::size_t>(grid.cellCount()), 0),
      supportSlot_(static_cast<std::size_t>(grid.cellCount()), -1) {}

void MapEstimator::touch(int cell) {
  if (!touchedFlag_[static_cast<std::size_t>(cell)]) {
    touchedFlag_[static_cast<std::size_t>(cell)] = 1;
    touched_.push_back(cell);
  }
}

double& MapEstimator::mEntry(int p, int q) {
  if (p > q) std::swap(p, q);
  return mUpper_[static_cast<std::size_t>(p)][q];
}

void MapEstimator::addDirect(int cell, double value, double variance, int count) {
  if (!(variance > 0.0)) throw std::invalid_argument("measurement variance must be positive");
  if (cell < 0 || cell >= grid_.cellCount()) throw std::out_of_range("cell index off the map");
  if (count <= 0) return;
  const std::size_t j = static_cast<std::size_t>(cell);
  const double oldPrecision = precision_[j];
  const double newPrecision = oldPrecision + count / variance;
  if (const std::vector<int>* cols = columnsOf(cell)) {
    // M = C^-1 + U^T D^-1 U: every pair of averages through this cell sees 1/D_j change.
    const double change = 1.0 / newPrecision - 1.0 / oldPrecision;
    for (std::size_t a = 0; a < cols->size(); ++a)
      for (std::size_t b = a; b < cols->size(); ++b) mEntry((*cols)[a], (*cols)[b]) += change;
    factorDirty_ = true;
  }
  precision_[j] = newPrecision;
  information_[j] += count * value / variance;
  touch(cell);
  changedDirect_.push_back(cell);
  meanDirty_ = true;
}

void MapEstimator::addAverage(const std::vector<int>& cells, double value, double variance) {
  if (cells.empty()) throw std::invalid_argument("an average needs at least one cell");
  if (cells.size() == 1) {
    addDirect(cells.front(), value, variance);
    return;
  }
  if (!(variance > 0.0)) throw std::invalid_argument("measurement variance must be positive");
  for (int cell : cells)
    if (cell < 0 || cell >= grid_.cellCount()) throw std::out_of_range("cell index off the map");
  const double s = static_cast<double>(cells.size());
  const int q = static_cast<int>(columns_.size());
  columns_.push_back(Column{cells, s * s * variance});
  mUpper_.emplace_back();
  double diagonal = s * s * variance;
  for (int cell : cells) {
    const std::size_t j = static_cast<std::size_t>(cell);
    const double inverse = 1.0 / precision_[j];
    diagonal += inverse;
    if (supportSlot_[j] < 0) {
      supportSlot_[j] = static_cast<int>(supportCells_.size());
      supportCells_.push_back(cell);
      supportColumns_.emplace_back();
    }
    std::vector<int>& cols = supportColumns_[static_cast<std::size_t>(supportSlot_[j])];
    for (int p : cols) mEntry(p, q) += inverse;
    cols.push_back(q);
    // eta += a o / V with a = (1/s) 1_S.
    information_[j] += value / (s * variance);
    touch(cell);
  }
  mEntry(q, q) += diagonal;
  factorDirty_ = true;
  meanDirty_ = true;
}

void MapEstimator::factorise() {
  if (!factorDirty_ && factor_.valid) return;
  const int m = static_cast<int>(columns_.size());
  std::vector<Eigen::Triplet<double>> triplets;
  for (int p = 0; p < m; ++p)
    for (const auto& entry : mUpper_[static_cast<std::size_t>(p)]) triplets.emplace_back(entry.first, p, entry.second);
  Eigen::SparseMatrix<double> matrix(m, m);
  matrix.setFromTriplets(triplets.begin(), triplets.end());  // lower triangle (row >= col)
  factor_.ldlt.compute(matrix);
  if (factor_.ldlt.info() != Eigen::Success) throw std::runtime_error("decoder: factorisation of M failed");
  factor_.valid = true;
  factorDirty_ = false;
}

void MapEstimator::solve() {
  if (!meanDirty_) return;
  for (int cell : changedDirect_) {
    const std::size_t j = static_cast<std::size_t>(cell);
    mean_[j] = information_[j] / precision_[j];
  }
  changedDirect_.clear();
  if (!columns_.empty()) {
    factorise();
    // x = y - D^-1 U M^-1 U^T y, with y = D^-1 eta.
    Eigen::VectorXd z(static_cast<Eigen::Index>(columns_.size()));
    for (std::size_t p = 0; p < columns_.size(); ++p) {
      double sum = 0.0;
      for (int cell : columns_[p].cells)
        sum += information_[static_cast<std::size_t>(cell)] / precision_[static_cast<std::size_t>(cell)];
      z[static_cast<Eigen::Index>(p)] = sum;
    }
    const Eigen::VectorXd w = factor_.ldlt.solve(z);
    for (std::size_t slot = 0; slot < supportCells_.size(); ++slot) {
      const std::size_t j = static_cast<std::size_t>(supportCells_[slot]);
      double sum = 0.0;
      for (int p : supportColumns_[slot]) sum += w[p];
      mean_[j] = (information_[j] - sum) / precision_[j];
    }
  }
  meanDirty_ = false;
}

const std::vector<double>& MapEstimator::mean() {
  solve();
  return mean_;
}

std::vector<double> MapEstimator::projectedMean() {
  std::vector<double> projected = mean();
  for (double& v : projected) v = std::min(1.0, std::max(0.0, v));
  return projected;
}

Eigen::MatrixXd MapEstimator::covarianceBlock(const std::vector<int>& cells) {
  const Eigen::Index n = static_cast<Eigen::Index>(cells.size());
  Eigen::MatrixXd block = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index a = 0; a < n; ++a) block(a, a) = 1.0 / precision_[static_cast<std::size_t>(cells[static_cast<std::size_t>(a)])];
  // Columns of U touching the block, and F = U^T D^-1 E_cells restricted to them.
  std::vector<int> cols;
  for (int cell : cells)
    if (const std::vector<int>* c = columnsOf(cell)) cols.insert(cols.end(), c->begin(), c->end());
  if (cols.empty()) return block;
  factorise();
  std::sort(cols.begin(), cols.end());
  cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
  const Eigen::Index k = static_cast<Eigen::Index>(cols.size());
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(k, n);
  for (Eigen::Index a = 0; a < n; ++a) {
    const int cell = cells[static_cast<std::size_t>(a)];
    const std::vector<int>* c = columnsOf(cell);
    if (!c) continue;
    for (int p : *c) {
      const Eigen::Index row = std::lower_bound(cols.begin(), cols.end(), p) - cols.begin();
      f(row, a) = 1.0 / precision_[static_cast<std::size_t>(cell)];
    }
  }
  // (M^-1)[cols, cols] from one solve per column.
  const Eigen::Index m = static_cast<Eigen::Index>(columns_.size());
  Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(m, k);
  for (Eigen::Index i = 0; i < k; ++i) unit(cols[static_cast<std::size_t>(i)], i) = 1.0;
  const Eigen::MatrixXd inverseColumns = factor_.ldlt.solve(unit);
  Eigen::MatrixXd inverseBlock(k, k);
  for (Eigen::Index i = 0; i < k; ++i) inverseBlock.row(i) = inverseColumns.row(cols[static_cast<std::size_t>(i)]);
  block.noalias() -= f.transpose() * (inverseBlock * f);
  return block;
}

MapEstimator::SparseRows MapEstimator::covarianceTimes(const std::vector<int>& cells, const Eigen::MatrixXd& delta) {
  const Eigen::Index rhs = delta.cols();
  SparseRows out;
  out.cells = cells;
  Eigen::MatrixXd scaled(static_cast<Eigen::Index>(cells.size()), rhs);  // D^-1 Delta on `cells`
  for (std::size_t a = 0; a < cells.size(); ++a)
    scaled.row(static_cast<Eigen::Index>(a)) = delta.row(static_cast<Eigen::Index>(a)) / precision_[static_cast<std::size_t>(cells[a])];
  bool any = false;
  for (int cell : cells) any = any || columnsOf(cell) != nullptr;
  if (!any) {
    out.values = std::move(scaled);
    return out;
  }
  factorise();
  // T = U^T D^-1 Delta; W = M^-1 T; result = D^-1 Delta - D^-1 U W.
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(columns_.size()), rhs);
  for (std::size_t a = 0; a < cells.size(); ++a)
    if (const std::vector<int>* c = columnsOf(cells[a]))
      for (int p : *c) t.row(p) += scaled.row(static_cast<Eigen::Index>(a));
  const Eigen::MatrixXd w = factor_.ldlt.solve(t);
  // Rows: `cells` first, then the remaining support cells.
  std::vector<Eigen::Index> rowOfSlot(supportCells_.size(), -1);
  for (std::size_t a = 0; a < cells.size(); ++a) {
    const int slot = supportSlot_[static_cast<std::size_t>(cells[a])];
    if (slot >= 0) rowOfSlot[static_cast<std::size_t>(slot)] = static_cast<Eigen::Index>(a);
  }
  Eigen::Index rows = static_cast<Eigen::Index>(cells.size());
  for (std::size_t slot = 0; slot < supportCells_.size(); ++slot)
    if (rowOfSlot[slot] < 0) {
      rowOfSlot[slot] = rows++;
      out.cells.push_back(supportCells_[slot]);
    }
  out.values.setZero(rows, rhs);
  out.values.topRows(static_cast<Eigen::Index>(cells.size())) = scaled;
  Eigen::VectorXd sum(rhs);
  for (std::size_t slot = 0; slot < supportCells_.size(); ++slot) {
    sum.setZero();
    for (int p : supportColumns_[slot]) sum += w.row(p).transpose();
    out.values.row(rowOfSlot[slot]) -= sum.transpose() / precision_[static_cast<std::size_t>(supportCells_[slot])];
  }
  return out;
}

}  // namespace mapcomm
