#include "mapcomm/core/MapEstimator.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace mapcomm {
namespace {
double clamp01(double v) { return std::min(1.0, std::max(0.0, v)); }
}  // namespace

MapEstimator::Factorisation kalmanFactorisation(DecoderKind decoder) {
  return decoder == DecoderKind::KalmanSparse ? MapEstimator::Factorisation::Sparse : MapEstimator::Factorisation::Envelope;
}

DecoderFactory kalmanDecoderFactory(MapEstimator::Factorisation factorisation) {
  return [factorisation](const GridShape& grid, double priorMean) -> std::unique_ptr<MapDecoder> {
    return std::make_unique<MapEstimator>(grid, priorMean, factorisation);
  };
}

std::vector<double> MapDecoder::projectedMean() {
  update();
  const int n = cellCount();
  std::vector<double> estimate(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) estimate[static_cast<std::size_t>(j)] = projectedMeanAt(j);
  return estimate;
}

MapEstimator::MapEstimator(GridShape grid, double priorMean, Factorisation factorisation)
    : grid_(grid),
      priorMean_(priorMean),
      slotOf_(static_cast<std::size_t>(grid.cellCount()), -1),
      factorisation_(factorisation) {}

void MapEstimator::factorise() {
  if (factorisation_ == Factorisation::Envelope) {
    m_.factorise();
    return;
  }
  if (sparse_.valid && sparse_.version == m_.version()) return;
  // M's lower triangle as a sparse matrix: the entries the averages' overlaps created (the
  // envelope's other entries are structural zeros, left out as before the envelope storage).
  const int m = m_.size();
  std::vector<Eigen::Triplet<double>> triplets;
  for (int q = 0; q < m; ++q)
    for (int p : sparse_.rows[static_cast<std::size_t>(q)]) triplets.emplace_back(q, p, m_.at(q, p));
  Eigen::SparseMatrix<double> matrix(m, m);
  matrix.setFromTriplets(triplets.begin(), triplets.end());
  // The ordering (AMD) and the symbolic analysis depend on M's pattern alone, which only a new
  // average changes: without one, factorize() gives what compute() would, bit for bit.
  if (sparse_.analysedSize == m) {
    sparse_.ldlt.factorize(matrix);
  } else {
    sparse_.ldlt.compute(matrix);
    sparse_.analysedSize = m;
  }
  if (sparse_.ldlt.info() != Eigen::Success) throw std::runtime_error("decoder: factorisation of M failed");
  sparse_.valid = true;
  sparse_.version = m_.version();
}

template <class Matrix>
void MapEstimator::solveM(Matrix& b) const {
  if (factorisation_ == Factorisation::Envelope) {
    m_.solveInPlace(b);
    return;
  }
  Matrix x = sparse_.ldlt.solve(b);
  b = std::move(x);
}

int MapEstimator::slotFor(int cell) {
  int& slot = slotOf_[static_cast<std::size_t>(cell)];
  if (slot < 0) {
    slot = static_cast<int>(cellOfSlot_.size());
    cellOfSlot_.push_back(cell);
    precision_.push_back(1.0);
    information_.push_back(priorMean_);
    mean_.push_back(priorMean_);
    reported_.push_back(clamp01(priorMean_));
    reportStamp_.push_back(0);
    columnsThrough_.emplace_back();
    supportRank_.push_back(-1);
    meanStamp_.push_back(0);
  }
  return slot;
}

void MapEstimator::markForReport(int slot) {
  if (reportStamp_[static_cast<std::size_t>(slot)] == reportRound_) return;
  reportStamp_[static_cast<std::size_t>(slot)] = reportRound_;
  reportCandidates_.push_back(slot);
}

void MapEstimator::addDirect(int cell, double value, double variance, int count) {
  if (!(variance > 0.0)) throw std::invalid_argument("measurement variance must be positive");
  if (cell < 0 || cell >= grid_.cellCount()) throw std::out_of_range("cell index off the map");
  if (count <= 0) return;
  const int slot = slotFor(cell);
  const std::size_t j = static_cast<std::size_t>(slot);
  const double oldPrecision = precision_[j];
  const double newPrecision = oldPrecision + count / variance;
  const std::vector<int>& cols = columnsThrough_[j];
  if (!cols.empty()) {
    // M = C^-1 + U^T D^-1 U: every pair of averages through this cell sees 1/D_j change.
    const double change = 1.0 / newPrecision - 1.0 / oldPrecision;
    for (std::size_t a = 0; a < cols.size(); ++a)
      for (std::size_t b = a; b < cols.size(); ++b) m_.entry(cols[a], cols[b]) += change;
  }
  precision_[j] = newPrecision;
  information_[j] += count * value / variance;
  changedDirect_.push_back(slot);
  if (!cols.empty()) zStale_.push_back(slot);
  markForReport(slot);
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
  Column column{{}, s * s * variance};
  column.slots.reserve(cells.size());
  // M's new row q couples to every earlier average sharing a cell; the earliest bounds its envelope.
  int first = q;
  for (int cell : cells) {
    const int slot = slotOf_[static_cast<std::size_t>(cell)];
    if (slot >= 0 && !columnsThrough_[static_cast<std::size_t>(slot)].empty())
      first = std::min(first, columnsThrough_[static_cast<std::size_t>(slot)].front());
  }
  m_.appendRow(first);
  std::vector<int> pattern;  // Sparse: row q's off-diagonal columns
  double diagonal = s * s * variance;
  for (int cell : cells) {
    const int slot = slotFor(cell);
    const std::size_t j = static_cast<std::size_t>(slot);
    column.slots.push_back(slot);
    const double inverse = 1.0 / precision_[j];
    diagonal += inverse;
    std::vector<int>& cols = columnsThrough_[j];
    if (cols.empty()) {
      supportRank_[j] = static_cast<int>(supportSlots_.size());
      supportSlots_.push_back(slot);
    } else {
      zStale_.push_back(slot);  // its eta changes: the earlier averages through it get a new z
    }
    for (int p : cols) {
      m_.entry(p, q) += inverse;
      if (factorisation_ == Factorisation::Sparse) pattern.push_back(p);
    }
    cols.push_back(q);
    // eta += a o / V with a = (1/s) 1_S.
    information_[j] += value / (s * variance);
  }
  columns_.push_back(std::move(column));
  m_.entry(q, q) += diagonal;
  if (factorisation_ == Factorisation::Sparse) {
    std::sort(pattern.begin(), pattern.end());
    pattern.erase(std::unique(pattern.begin(), pattern.end()), pattern.end());
    pattern.push_back(q);
    sparse_.rows.push_back(std::move(pattern));
  }
  meanDirty_ = true;
}

double MapEstimator::meanThroughAverages(std::size_t j, const Eigen::VectorXd& w) const {
  double sum = 0.0;
  for (int p : columnsThrough_[j]) sum += w[p];
  return (information_[j] - sum) / precision_[j];
}

void MapEstimator::solveEnvelope() {
  const int m = static_cast<int>(columns_.size());
  const int known = static_cast<int>(z_.size());  // averages the last solve knew
  z_.conservativeResize(m);
  auto zOf = [this](int p) {
    double sum = 0.0;
    for (int slot : columns_[static_cast<std::size_t>(p)].slots)
      sum += information_[static_cast<std::size_t>(slot)] / precision_[static_cast<std::size_t>(slot)];
    return sum;
  };
  // Every change of M since the last solve is in the rows of the averages through a slot whose D
  // changed (addDirect) or in new rows (addAverage): z's changes cover them.
  int from = known;
  for (int p = known; p < m; ++p) z_[p] = zOf(p);
  ++meanRound_;  // also marks the averages whose z is redone, each once
  zStamp_.resize(static_cast<std::size_t>(m), 0);
  for (int slot : zStale_)
    for (int p : columnsThrough_[static_cast<std::size_t>(slot)]) {
      if (p >= known) break;  // ascending: the new ones are done
      if (zStamp_[static_cast<std::size_t>(p)] == meanRound_) continue;
      zStamp_[static_cast<std::size_t>(p)] = meanRound_;
      z_[p] = zOf(p);
      from = std::min(from, p);
    }
  m_.factorise();
  const int lowest = m_.resolve(z_, from, envelopeSolve_);
  const Eigen::VectorXd& w = envelopeSolve_.solution;
  // New means for the cells of the averages whose value was recomputed, in supportSlots_ order
  // (the order of the full solve's report), each once.
  std::size_t firstRank = supportSlots_.size();
  for (int p = lowest; p < m; ++p)
    for (int slot : columns_[static_cast<std::size_t>(p)].slots) {
      meanStamp_[static_cast<std::size_t>(slot)] = meanRound_;
      firstRank = std::min(firstRank, static_cast<std::size_t>(supportRank_[static_cast<std::size_t>(slot)]));
    }
  for (std::size_t r = firstRank; r < supportSlots_.size(); ++r) {
    const int slot = supportSlots_[r];
    if (meanStamp_[static_cast<std::size_t>(slot)] != meanRound_) continue;
    mean_[static_cast<std::size_t>(slot)] = meanThroughAverages(static_cast<std::size_t>(slot), w);
    markForReport(slot);
  }
}

void MapEstimator::solve() {
  if (!meanDirty_) return;
  for (int slot : changedDirect_) {
    const std::size_t j = static_cast<std::size_t>(slot);
    mean_[j] = information_[j] / precision_[j];
  }
  changedDirect_.clear();
  if (!columns_.empty() && factorisation_ == Factorisation::Envelope) {
    solveEnvelope();
  } else if (!columns_.empty()) {
    factorise();
    // x = y - D^-1 U M^-1 U^T y, with y = D^-1 eta.
    Eigen::VectorXd z(static_cast<Eigen::Index>(columns_.size()));
    for (std::size_t p = 0; p < columns_.size(); ++p) {
      double sum = 0.0;
      for (int slot : columns_[p].slots)
        sum += information_[static_cast<std::size_t>(slot)] / precision_[static_cast<std::size_t>(slot)];
      z[static_cast<Eigen::Index>(p)] = sum;
    }
    solveM(z);
    const Eigen::VectorXd& w = z;
    for (int slot : supportSlots_) {
      mean_[static_cast<std::size_t>(slot)] = meanThroughAverages(static_cast<std::size_t>(slot), w);
      markForReport(slot);
    }
  }
  zStale_.clear();  // Envelope: used above; Sparse recomputes every z and needs no list
  meanDirty_ = false;
}

const std::vector<int>& MapEstimator::update() {
  solve();
  changedCells_.clear();
  for (int slot : reportCandidates_) {
    const std::size_t j = static_cast<std::size_t>(slot);
    const double projected = clamp01(mean_[j]);
    if (projected != reported_[j]) {
      reported_[j] = projected;
      changedCells_.push_back(cellOfSlot_[j]);
    }
  }
  reportCandidates_.clear();
  ++reportRound_;
  return changedCells_;
}

double MapEstimator::projectedMeanAt(int cell) const {
  const int slot = slotOf_[static_cast<std::size_t>(cell)];
  return slot < 0 ? clamp01(priorMean_) : reported_[static_cast<std::size_t>(slot)];
}

double MapEstimator::mean(int cell) {
  solve();
  const int slot = slotOf_[static_cast<std::size_t>(cell)];
  return slot < 0 ? priorMean_ : mean_[static_cast<std::size_t>(slot)];
}

Eigen::MatrixXd MapEstimator::covarianceBlock(const std::vector<int>& cells) {
  const Eigen::Index n = static_cast<Eigen::Index>(cells.size());
  Eigen::MatrixXd block = Eigen::MatrixXd::Zero(n, n);
  std::vector<int> slots(cells.size());
  for (Eigen::Index a = 0; a < n; ++a) {
    slots[static_cast<std::size_t>(a)] = slotOf_[static_cast<std::size_t>(cells[static_cast<std::size_t>(a)])];
    const int slot = slots[static_cast<std::size_t>(a)];
    block(a, a) = slot < 0 ? 1.0 : 1.0 / precision_[static_cast<std::size_t>(slot)];
  }
  // Columns of U touching the block, and F = U^T D^-1 E_cells restricted to them.
  std::vector<int> cols;
  for (int slot : slots)
    if (slot >= 0) cols.insert(cols.end(), columnsThrough_[static_cast<std::size_t>(slot)].begin(), columnsThrough_[static_cast<std::size_t>(slot)].end());
  if (cols.empty()) return block;
  factorise();
  std::sort(cols.begin(), cols.end());
  cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
  const Eigen::Index k = static_cast<Eigen::Index>(cols.size());
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(k, n);
  for (Eigen::Index a = 0; a < n; ++a) {
    const int slot = slots[static_cast<std::size_t>(a)];
    if (slot < 0) continue;
    for (int p : columnsThrough_[static_cast<std::size_t>(slot)]) {
      const Eigen::Index row = std::lower_bound(cols.begin(), cols.end(), p) - cols.begin();
      f(row, a) = 1.0 / precision_[static_cast<std::size_t>(slot)];
    }
  }
  // (M^-1)[cols, cols] from one solve per column.
  const Eigen::Index m = static_cast<Eigen::Index>(columns_.size());
  Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(m, k);
  for (Eigen::Index i = 0; i < k; ++i) unit(cols[static_cast<std::size_t>(i)], i) = 1.0;
  solveM(unit);
  const Eigen::MatrixXd& inverseColumns = unit;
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
  bool any = false;
  for (std::size_t a = 0; a < cells.size(); ++a) {
    const int slot = slotOf_[static_cast<std::size_t>(cells[a])];
    const double precision = slot < 0 ? 1.0 : precision_[static_cast<std::size_t>(slot)];
    scaled.row(static_cast<Eigen::Index>(a)) = delta.row(static_cast<Eigen::Index>(a)) / precision;
    any = any || (slot >= 0 && !columnsThrough_[static_cast<std::size_t>(slot)].empty());
  }
  if (!any) {
    out.values = std::move(scaled);
    return out;
  }
  factorise();
  // T = U^T D^-1 Delta; W = M^-1 T; result = D^-1 Delta - D^-1 U W.
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(columns_.size()), rhs);
  for (std::size_t a = 0; a < cells.size(); ++a) {
    const int slot = slotOf_[static_cast<std::size_t>(cells[a])];
    if (slot < 0) continue;
    for (int p : columnsThrough_[static_cast<std::size_t>(slot)]) t.row(p) += scaled.row(static_cast<Eigen::Index>(a));
  }
  solveM(t);
  const Eigen::MatrixXd& w = t;
  // Rows: `cells` first, then the remaining support cells.
  std::unordered_map<int, Eigen::Index> rowOfSlot;
  rowOfSlot.reserve(cells.size());
  for (std::size_t a = 0; a < cells.size(); ++a) {
    const int slot = slotOf_[static_cast<std::size_t>(cells[a])];
    if (slot >= 0) rowOfSlot.emplace(slot, static_cast<Eigen::Index>(a));
  }
  std::vector<Eigen::Index> rowOfSupport(supportSlots_.size());
  Eigen::Index rows = static_cast<Eigen::Index>(cells.size());
  for (std::size_t i = 0; i < supportSlots_.size(); ++i) {
    const auto found = rowOfSlot.find(supportSlots_[i]);
    if (found != rowOfSlot.end()) {
      rowOfSupport[i] = found->second;
    } else {
      rowOfSupport[i] = rows++;
      out.cells.push_back(cellOfSlot_[static_cast<std::size_t>(supportSlots_[i])]);
    }
  }
  out.values.setZero(rows, rhs);
  out.values.topRows(static_cast<Eigen::Index>(cells.size())) = scaled;
  Eigen::VectorXd sum(rhs);
  for (std::size_t i = 0; i < supportSlots_.size(); ++i) {
    const std::size_t j = static_cast<std::size_t>(supportSlots_[i]);
    sum.setZero();
    for (int p : columnsThrough_[j]) sum += w.row(p).transpose();
    out.values.row(rowOfSupport[i]) -= sum.transpose() / precision_[j];
  }
  return out;
}

}  // namespace mapcomm
