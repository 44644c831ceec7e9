#pragma once
// Dense reference for the decoder: the paper's Kalman form (equation 5) with the full N x N
// covariance, one scalar measurement at a time. Only for small maps (N <= 4096).
#include <Eigen/Dense>
#include <vector>

namespace mapcomm::testing {

class DenseKalman {
 public:
  DenseKalman(int cellCount, double priorMean)
      : mean_(Eigen::VectorXd::Constant(cellCount, priorMean)), covariance_(Eigen::MatrixXd::Identity(cellCount, cellCount)) {}

  /// o = a^T x + v, v ~ N(0, variance), a = (1/|cells|) 1_cells.
  void update(const std::vector<int>& cells, double value, double variance) {
    const double weight = 1.0 / static_cast<double>(cells.size());
    Eigen::VectorXd sigmaA = Eigen::VectorXd::Zero(mean_.size());  // Sigma a
    for (int j : cells) sigmaA += weight * covariance_.col(j);
    double predicted = 0.0, innovationVariance = variance;
    for (int j : cells) {
      predicted += weight * mean_[j];
      innovationVariance += weight * sigmaA[j];
    }
    const Eigen::VectorXd gain = sigmaA / innovationVariance;
    mean_ += gain * (value - predicted);
    covariance_.noalias() -= gain * sigmaA.transpose();
  }

  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::MatrixXd& covariance() const { return covariance_; }

 private:
  Eigen::VectorXd mean_;
  Eigen::MatrixXd covariance_;
};

}  // namespace mapcomm::testing
