#include "mapcomm/core/Encoder.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <unordered_map>

#include "mapcomm/core/Abstraction.hpp"

namespace mapcomm {

bool SensedMap::sense(int cell, double value) {
  const std::size_t j = static_cast<std::size_t>(cell);
  values[j] = value;
  if (sensed[j]) return false;
  sensed[j] = 1;
  cells.push_back(cell);
  return true;
}

namespace {
double clamp01(double v) { return std::min(1.0, std::max(0.0, v)); }
}  // namespace

EncoderChoice selectAbstraction(MapEstimator& mirror, const SensedMap& sensed, const std::vector<double>& weights,
                                const Codebook& codebook, const Cell& centre, double variance, double lambdaPerCell) {
  const GridShape& grid = mirror.grid();
  const std::vector<double>& mean = mirror.mean();

  // Residual term of J without a new abstraction, over every sensed cell.
  auto cellTerm = [&](int j, double estimate) {
    const double r = weights[static_cast<std::size_t>(j)] * (sensed.values[static_cast<std::size_t>(j)] - clamp01(estimate));
    return r * r;
  };
  double baseCost = 0.0;
  for (int j : sensed.cells) baseCost += cellTerm(j, mean[static_cast<std::size_t>(j)]);

  // Sigma restricted to the window, shared by every template (templates only combine window cells).
  const std::vector<int> cellsInWindow = windowCells(grid, codebook.window(), centre);
  std::unordered_map<int, Eigen::Index> local;
  for (std::size_t a = 0; a < cellsInWindow.size(); ++a) local[cellsInWindow[a]] = static_cast<Eigen::Index>(a);
  const Eigen::MatrixXd sigmaWindow = mirror.covarianceBlock(cellsInWindow);
  const Eigen::Index w = static_cast<Eigen::Index>(cellsInWindow.size());

  EncoderChoice choice;
  choice.costs.resize(static_cast<std::size_t>(codebook.size()));
  double best = 0.0;
  for (int theta = 0; theta < codebook.size(); ++theta) {
    const std::vector<AbstractionRow> rows = abstractionRows(grid, codebook, theta, centre);
    const Eigen::Index k = static_cast<Eigen::Index>(rows.size());
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(k, w);  // A^theta in window coordinates
    for (Eigen::Index i = 0; i < k; ++i) {
      const auto& cells = rows[static_cast<std::size_t>(i)].cells;
      for (int cell : cells) a(i, local[cell]) = 1.0 / static_cast<double>(cells.size());
    }
    Eigen::VectorXd xTilde(w), xHat(w);
    for (Eigen::Index c = 0; c < w; ++c) {
      xTilde[c] = sensed.values[static_cast<std::size_t>(cellsInWindow[static_cast<std::size_t>(c)])];
      xHat[c] = mean[static_cast<std::size_t>(cellsInWindow[static_cast<std::size_t>(c)])];
    }
    // Kalman gain applied to the noise-free innovation: delta = A^T (A Sigma A^T + V)^-1 (A x~ - A x^).
    Eigen::MatrixXd s = a * sigmaWindow * a.transpose();
    s.diagonal().array() += variance;
    const Eigen::VectorXd innovation = a * (xTilde - xHat);
    const Eigen::VectorXd delta = a.transpose() * s.ldlt().solve(innovation);
    const MapEstimator::SparseVector change = mirror.covarianceTimes(cellsInWindow, delta);

    double cost = baseCost + lambdaPerCell * static_cast<double>(k);
    for (std::size_t i = 0; i < change.cells.size(); ++i) {
      const int j = change.cells[i];
      if (!sensed.sensed[static_cast<std::size_t>(j)]) continue;
      const double before = mean[static_cast<std::size_t>(j)];
      cost += cellTerm(j, before + change.values[i]) - cellTerm(j, before);
    }
    choice.costs[static_cast<std::size_t>(theta)] = cost;
    if (choice.theta < 0 || cost < best) {
      best = cost;
      choice.theta = theta;
    }
  }
  return choice;
}

}  // namespace mapcomm
