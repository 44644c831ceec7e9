#include "mapcomm/core/EnvelopeLdlt.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace mapcomm {

void EnvelopeLdlt::appendRow(int first) {
  const int n = size();
  first_.push_back(first);
  a_.emplace_back(static_cast<std::size_t>(n - first + 1), 0.0);
  l_.emplace_back(static_cast<std::size_t>(n - first + 1), 0.0);
  stored_ += static_cast<std::size_t>(n - first + 1);
  staleFrom_ = std::min(staleFrom_, n);
  ++version_;
}

double& EnvelopeLdlt::entry(int p, int q) {
  if (p > q) std::swap(p, q);
  staleFrom_ = std::min(staleFrom_, q);
  ++version_;
  return a_[static_cast<std::size_t>(q)][static_cast<std::size_t>(p - first_[static_cast<std::size_t>(q)])];
}

void EnvelopeLdlt::factorise() {
  const int n = size();
  std::vector<double> scaled;  // L(q, k) D(k) for the row being factorised
  for (int q = staleFrom_; q < n; ++q) {
    const std::size_t qs = static_cast<std::size_t>(q);
    const int fq = first_[qs];
    const std::vector<double>& a = a_[qs];
    std::vector<double>& l = l_[qs];
    scaled.assign(static_cast<std::size_t>(q - fq), 0.0);
    // L(q, i) = (A(q, i) - sum_k L(q, k) D(k) L(i, k)) / D(i), k from max(first(q), first(i)) to i - 1.
    for (int i = fq; i < q; ++i) {
      const std::size_t is = static_cast<std::size_t>(i);
      const int fi = first_[is];
      const std::vector<double>& li = l_[is];
      double sum = a[static_cast<std::size_t>(i - fq)];
      for (int k = std::max(fq, fi); k < i; ++k)
        sum -= scaled[static_cast<std::size_t>(k - fq)] * li[static_cast<std::size_t>(k - fi)];
      const double d = li.back();
      l[static_cast<std::size_t>(i - fq)] = sum / d;
      scaled[static_cast<std::size_t>(i - fq)] = sum;  // = L(q, i) D(i)
    }
    double d = a.back();
    for (int k = fq; k < q; ++k) d -= scaled[static_cast<std::size_t>(k - fq)] * l[static_cast<std::size_t>(k - fq)];
    if (!(d > 0.0)) throw std::runtime_error("decoder: M is not positive definite (pivot " + std::to_string(q) + ")");
    l.back() = d;
  }
  staleFrom_ = n;
}

void EnvelopeLdlt::solveInPlace(Eigen::Ref<Eigen::MatrixXd> b) const {
  const int n = size();
  for (Eigen::Index c = 0; c < b.cols(); ++c) {
    auto x = b.col(c);
    // L y = b (forward), then D, then L^T x = y (backward, by rows of L).
    for (int q = 0; q < n; ++q) {
      const std::vector<double>& l = l_[static_cast<std::size_t>(q)];
      const int fq = first_[static_cast<std::size_t>(q)];
      double sum = x[q];
      for (int k = fq; k < q; ++k) sum -= l[static_cast<std::size_t>(k - fq)] * x[k];
      x[q] = sum;
    }
    for (int q = 0; q < n; ++q) x[q] /= l_[static_cast<std::size_t>(q)].back();
    for (int q = n - 1; q >= 0; --q) {
      const std::vector<double>& l = l_[static_cast<std::size_t>(q)];
      const int fq = first_[static_cast<std::size_t>(q)];
      const double xq = x[q];
      for (int k = fq; k < q; ++k) x[k] -= l[static_cast<std::size_t>(k - fq)] * xq;
    }
  }
}

}  // namespace mapcomm
