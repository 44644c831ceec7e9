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

int EnvelopeLdlt::resolve(const Eigen::VectorXd& b, int from, Solve& s) const {
  const int n = size();
  from = std::max(0, std::min(from, n));
  s.forward.conservativeResize(n);
  s.solution.conservativeResize(n);
  s.work.resize(n);
  // Forward, as solveInPlace: rows below `from` keep their values (same b, same L).
  for (int q = from; q < n; ++q) {
    const std::vector<double>& l = l_[static_cast<std::size_t>(q)];
    const int fq = first_[static_cast<std::size_t>(q)];
    double sum = b[q];
    for (int k = fq; k < q; ++k) sum -= l[static_cast<std::size_t>(k - fq)] * s.forward[k];
    s.forward[q] = sum;
  }
  // Backward, as solveInPlace (x_k starts at forward_k / D_k, then loses L(q, k) x_q for q from
  // the last row down), over running values set up on first use: rows are taken downwards, so
  // the values set up so far are always the range [ready, n).
  int ready = n;
  // reach: the lowest column into which a row whose L or value may differ from the last call's
  // (rows >= from, or a changed value) subtracts. Below both `from` and reach, every running
  // value is the last call's at this point, and the rest of the pass repeats the last call's.
  int reach = n;
  int q = n - 1;
  for (; q >= 0; --q) {
    if (q < from && q < reach) break;
    const std::vector<double>& l = l_[static_cast<std::size_t>(q)];
    const int fq = first_[static_cast<std::size_t>(q)];
    for (; ready > fq; --ready) s.work[ready - 1] = s.forward[ready - 1] / l_[static_cast<std::size_t>(ready - 1)].back();
    const double xq = s.work[q];
    if (q >= from || xq != s.solution[q]) reach = std::min(reach, fq);
    s.solution[q] = xq;
    for (int k = fq; k < q; ++k) s.work[k] -= l[static_cast<std::size_t>(k - fq)] * xq;
  }
  return q + 1;
}

}  // namespace mapcomm
