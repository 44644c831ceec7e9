#include "mapcomm/qp/QpDecoder.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mapcomm {
namespace {

double clamp01(double v) { return std::min(1.0, std::max(0.0, v)); }

std::string statusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "unknown";
}

// The QP for Ipopt. Variables: the n touched cells' x, then (elastic form only) one slack u_i
// per row. Objective sum (x - x0)^2 + sum u^2; constraint i: a_i^T x - s_i u_i = o_i (s_i = 0 in
// the exact form, where u does not exist); bounds 0 <= x <= 1, u free.
class QpProblem : public Ipopt::TNLP {
 public:
  int cells = 0;                   // n
  std::vector<double> prior;       // x0 per variable
  std::vector<int> rowStart{0};    // CSR over rows: variables rowVar[rowStart[i] .. rowStart[i+1])
  std::vector<int> rowVar;
  std::vector<double> rowCoeff;    // 1 / |S_i| for every entry of row i
  std::vector<double> rhs;         // o_i
  std::vector<double> slackCoeff;  // s_i (elastic only; empty otherwise)
  std::vector<double> solution;    // x after finalize_solution
  bool finalized = false;

  int rows() const { return static_cast<int>(rhs.size()); }
  bool elastic() const { return !slackCoeff.empty(); }
  int variables() const { return cells + (elastic() ? rows() : 0); }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnzJac, Ipopt::Index& nnzHess,
                    IndexStyleEnum& style) override {
    n = variables();
    m = rows();
    nnzJac = static_cast<Ipopt::Index>(rowVar.size()) + (elastic() ? rows() : 0);
    nnzHess = n;  // the diagonal
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m, Ipopt::Number* gl,
                       Ipopt::Number* gu) override {
    for (Ipopt::Index k = 0; k < n; ++k) {
      const bool cell = k < cells;
      xl[k] = cell ? 0.0 : -2e19;  // beyond nlp_lower_bound_inf: no bound
      xu[k] = cell ? 1.0 : 2e19;
    }
    for (Ipopt::Index i = 0; i < m; ++i) gl[i] = gu[i] = rhs[static_cast<std::size_t>(i)];
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool initX, Ipopt::Number* x, bool initZ, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool initLambda, Ipopt::Number*) override {
    if (!initX || initZ || initLambda) return false;  // only x is supplied (no warm start)
    for (Ipopt::Index k = 0; k < n; ++k) x[k] = k < cells ? prior[static_cast<std::size_t>(k)] : 0.0;
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& value) override {
    value = 0.0;
    for (Ipopt::Index k = 0; k < n; ++k) {
      const double d = x[k] - (k < cells ? prior[static_cast<std::size_t>(k)] : 0.0);
      value += d * d;
    }
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    for (Ipopt::Index k = 0; k < n; ++k) grad[k] = 2.0 * (x[k] - (k < cells ? prior[static_cast<std::size_t>(k)] : 0.0));
    return true;
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    for (Ipopt::Index i = 0; i < m; ++i) {
      double sum = 0.0;
      for (int e = rowStart[static_cast<std::size_t>(i)]; e < rowStart[static_cast<std::size_t>(i) + 1]; ++e)
        sum += rowCoeff[static_cast<std::size_t>(e)] * x[rowVar[static_cast<std::size_t>(e)]];
      if (elastic()) sum -= slackCoeff[static_cast<std::size_t>(i)] * x[cells + i];
      g[i] = sum;
    }
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index m, Ipopt::Index, Ipopt::Index* iRow,
                  Ipopt::Index* jCol, Ipopt::Number* values) override {
    Ipopt::Index k = 0;
    for (Ipopt::Index i = 0; i < m; ++i) {
      for (int e = rowStart[static_cast<std::size_t>(i)]; e < rowStart[static_cast<std::size_t>(i) + 1]; ++e, ++k) {
        if (values == nullptr) {
          iRow[k] = i;
          jCol[k] = rowVar[static_cast<std::size_t>(e)];
        } else {
          values[k] = rowCoeff[static_cast<std::size_t>(e)];
        }
      }
      if (elastic()) {
        if (values == nullptr) {
          iRow[k] = i;
          jCol[k] = cells + i;
        } else {
          values[k] = -slackCoeff[static_cast<std::size_t>(i)];
        }
        ++k;
      }
    }
    return true;
  }

  bool eval_h(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Number objFactor, Ipopt::Index, const Ipopt::Number*,
              bool, Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override {
    for (Ipopt::Index k = 0; k < n; ++k) {
      if (values == nullptr) {
        iRow[k] = k;
        jCol[k] = k;
      } else {
        values[k] = 2.0 * objFactor;  // the constraints are linear
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solution.assign(x, x + cells);
    finalized = true;
  }
};

}  // namespace

struct QpDecoder::Solver {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
};

std::size_t QpDecoder::KeyHash::operator()(const std::vector<int>& cells) const {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the cell indices
  for (int c : cells) {
    h ^= static_cast<std::uint32_t>(c);
    h *= 1099511628211ULL;
  }
  return static_cast<std::size_t>(h);
}

QpDecoder::QpDecoder(GridShape grid, double priorMean, QpDecoderOptions options)
    : grid_(grid),
      priorMean_(priorMean),
      options_(options),
      variableOf_(static_cast<std::size_t>(grid.cellCount()), -1),
      solver_(std::make_unique<Solver>()) {
  if (!(options_.penalty > 0.0)) throw std::invalid_argument("QpDecoder: penalty must be positive");
  solver_->app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *solver_->app->Options();
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");  // no banner
  o.SetNumericValue("tol", options_.tolerance);
  o.SetNumericValue("constr_viol_tol", options_.tolerance);
  o.SetIntegerValue("max_iter", options_.maxIterations);
  o.SetStringValue("mu_strategy", "adaptive");
  o.SetStringValue("hessian_constant", "yes");
  o.SetStringValue("jac_c_constant", "yes");
  o.SetStringValue("jac_d_constant", "yes");
  o.SetStringValue("honor_original_bounds", "yes");
  o.SetStringValue("linear_solver", "mumps");
  if (options_.equality == QpDecoderOptions::Equality::Exact) {
    o.SetStringValue("dependency_detector", "mumps");
    // Drop only rows that are dependent AND consistent; an inconsistent history then fails
    // loudly instead of losing rows silently.
    o.SetStringValue("dependency_detection_with_rhs", "yes");
  }
  std::istringstream noOptionsFile;  // never read ./ipopt.opt
  const Ipopt::ApplicationReturnStatus status = solver_->app->Initialize(noOptionsFile);
  if (status != Ipopt::Solve_Succeeded)
    throw std::runtime_error("QpDecoder: Ipopt initialisation failed (" + statusName(status) + ")");
}

QpDecoder::~QpDecoder() = default;

void QpDecoder::addRow(std::vector<int> sortedCells, double value, long long count) {
  if (!std::isfinite(value)) throw std::invalid_argument("QpDecoder: reading value is not finite");
  auto found = rowIndex_.find(sortedCells);
  if (found == rowIndex_.end()) {
    for (int c : sortedCells) {
      int& v = variableOf_[static_cast<std::size_t>(c)];
      if (v < 0) {
        v = static_cast<int>(touched_.size());
        touched_.push_back(c);
      }
    }
    found = rowIndex_.emplace(sortedCells, static_cast<int>(rows_.size())).first;
    rows_.push_back(Row{std::move(sortedCells), 0.0, 0});
  }
  Row& row = rows_[static_cast<std::size_t>(found->second)];
  row.sum += value * static_cast<double>(count);
  row.count += count;
  readings_ += count;
}

void QpDecoder::addDirect(int cell, double value, double variance, int count) {
  if (!(variance > 0.0)) throw std::invalid_argument("measurement variance must be positive");
  if (cell < 0 || cell >= grid_.cellCount()) throw std::out_of_range("cell index off the map");
  if (count <= 0) return;
  addRow({cell}, value, count);
}

void QpDecoder::addAverage(const std::vector<int>& cells, double value, double variance) {
  if (cells.empty()) throw std::invalid_argument("an average needs at least one cell");
  if (!(variance > 0.0)) throw std::invalid_argument("measurement variance must be positive");
  std::vector<int> sorted = cells;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    throw std::invalid_argument("an average's cells must be distinct");
  if (sorted.front() < 0 || sorted.back() >= grid_.cellCount()) throw std::out_of_range("cell index off the map");
  addRow(std::move(sorted), value, 1);
}

const std::vector<int>& QpDecoder::update() {
  std::vector<double> next = solveAll();
  if (estimate_.empty()) estimate_.assign(next.size(), clamp01(priorMean_));
  changed_.clear();
  for (std::size_t j = 0; j < next.size(); ++j)
    if (next[j] != estimate_[j]) changed_.push_back(static_cast<int>(j));
  estimate_ = std::move(next);
  return changed_;
}

double QpDecoder::projectedMeanAt(int cell) const {
  return estimate_.empty() ? clamp01(priorMean_) : estimate_[static_cast<std::size_t>(cell)];
}

std::vector<double> QpDecoder::solveAll() {
  const auto start = std::chrono::steady_clock::now();
  const double x0 = clamp01(priorMean_);
  std::vector<double> estimate(static_cast<std::size_t>(grid_.cellCount()), x0);
  lastSolve_ = QpSolveInfo{};
  lastSolve_.variables = variableCount();
  lastSolve_.rows = rowCount();
  if (rows_.empty()) return estimate;

  // Build the whole problem from the history, from scratch.
  const bool elastic = options_.equality == QpDecoderOptions::Equality::Elastic;
  Ipopt::SmartPtr<QpProblem> problem = new QpProblem();
  problem->cells = variableCount();
  problem->prior.assign(touched_.size(), x0);
  problem->rhs.reserve(rows_.size());
  if (elastic) problem->slackCoeff.reserve(rows_.size());
  for (const Row& row : rows_) {
    const double coeff = 1.0 / static_cast<double>(row.cells.size());
    for (int c : row.cells) {
      problem->rowVar.push_back(variableOf_[static_cast<std::size_t>(c)]);
      problem->rowCoeff.push_back(coeff);
    }
    problem->rowStart.push_back(static_cast<int>(problem->rowVar.size()));
    if (elastic) {
      problem->rhs.push_back(row.value());
      problem->slackCoeff.push_back(std::sqrt(options_.penalty / static_cast<double>(row.count)));
    } else {
      problem->rhs.push_back(clamp01(row.value()));  // a mean of values in [0, 1] lies in [0, 1]
    }
  }

  const Ipopt::ApplicationReturnStatus status = solver_->app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(problem));
  lastSolve_.status = static_cast<int>(status);
  lastSolve_.statusName = statusName(status);
  if (Ipopt::IsValid(solver_->app->Statistics())) lastSolve_.iterations = solver_->app->Statistics()->IterationCount();
  lastSolve_.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if ((status != Ipopt::Solve_Succeeded && status != Ipopt::Solved_To_Acceptable_Level) || !problem->finalized)
    throw std::runtime_error("QpDecoder: Ipopt failed on " + std::to_string(rowCount()) + " rows over " +
                             std::to_string(variableCount()) + " cells: status " + std::to_string(lastSolve_.status) +
                             " (" + lastSolve_.statusName + ")");
  for (std::size_t v = 0; v < touched_.size(); ++v) {
    const double value = problem->solution[v];
    if (!std::isfinite(value)) throw std::runtime_error("QpDecoder: Ipopt returned a non-finite estimate");
    estimate[static_cast<std::size_t>(touched_[v])] = clamp01(value);  // against Ipopt's bound relaxation
  }
  return estimate;
}

DecoderFactory qpDecoderFactory() { return qpDecoderFactory(QpDecoderOptions{}); }

DecoderFactory qpDecoderFactory(const QpDecoderOptions& options) {
  return [options](const GridShape& grid, double priorMean) -> std::unique_ptr<MapDecoder> {
    return std::make_unique<QpDecoder>(grid, priorMean, options);
  };
}

}  // namespace mapcomm
