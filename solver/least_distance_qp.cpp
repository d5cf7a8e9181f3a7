#include "solver/least_distance_qp.hpp"

#include <nlopt.h>

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace vh {
namespace {

using RowMajorMatrixMap =
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Relative to the largest pivot, below which a pivot of the KKT least-squares QR counts as zero
// (the multipliers of nearly dependent active constraints are not determined by the data).
constexpr double kRankThreshold = 1e-10;

// Which bounds of a variable are active in the KKT check.
enum BoundState : unsigned char { kFree = 0, kAtLower = 1, kAtUpper = 2, kAtBoth = 3 };

template <typename... Args>
std::string Format(const char* format, Args... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer), format, args...);
  return buffer;
}

std::string NloptCodeName(int code) {
  const char* name = nlopt_result_to_string(static_cast<nlopt_result>(code));
  return name != nullptr ? name : Format("unknown NLopt code %d", code);
}

void RequireValidSetup(int n, int m_eq, int m_in, const QpOptions& options) {
  if (n < 1) {
    throw std::invalid_argument("LeastDistanceQpSolver: n must be >= 1, got " + std::to_string(n));
  }
  if (m_eq < 0 || m_in < 0) {
    throw std::invalid_argument("LeastDistanceQpSolver: m_eq and m_in must be >= 0, got " +
                                std::to_string(m_eq) + " and " + std::to_string(m_in));
  }
  if (m_eq > n) {
    throw std::invalid_argument("LeastDistanceQpSolver: SLSQP needs m_eq <= n, got m_eq = " +
                                std::to_string(m_eq) + ", n = " + std::to_string(n));
  }
  if (!(std::isfinite(options.tolerance) && options.tolerance > 0.0)) {
    throw std::invalid_argument("LeastDistanceQpSolver: tolerance must be finite and > 0");
  }
  if (!(std::isfinite(options.kkt_tolerance) && options.kkt_tolerance > 0.0)) {
    throw std::invalid_argument("LeastDistanceQpSolver: kkt_tolerance must be finite and > 0");
  }
  if (options.max_iterations < 1) {
    throw std::invalid_argument("LeastDistanceQpSolver: max_iterations must be >= 1, got " +
                                std::to_string(options.max_iterations));
  }
}

template <typename Derived>
void RequireSize(const Eigen::DenseBase<Derived>& array, Eigen::Index rows, Eigen::Index cols,
                 const char* name) {
  if (array.rows() != rows || array.cols() != cols) {
    throw std::invalid_argument(
        Format("LeastDistanceQpSolver: %s is %ld x %ld, the solver was built for %ld x %ld", name,
               static_cast<long>(array.rows()), static_cast<long>(array.cols()),
               static_cast<long>(rows), static_cast<long>(cols)));
  }
}

// Empty if every entry is finite, else a message naming the first one that is not.
std::string NonFiniteEntry(const Eigen::MatrixXd& array, const char* name) {
  for (Eigen::Index j = 0; j < array.cols(); ++j) {
    for (Eigen::Index i = 0; i < array.rows(); ++i) {
      if (!std::isfinite(array(i, j))) {
        return Format("non-finite value %g in %s(%ld, %ld)", array(i, j), name,
                      static_cast<long>(i), static_cast<long>(j));
      }
    }
  }
  return {};
}

std::string NonFiniteEntry(const Eigen::VectorXd& array, const char* name) {
  for (Eigen::Index i = 0; i < array.size(); ++i) {
    if (!std::isfinite(array(i))) {
      return Format("non-finite value %g in %s[%ld]", array(i), name, static_cast<long>(i));
    }
  }
  return {};
}

}  // namespace

struct LeastDistanceQpSolver::Impl {
  Impl(int n, int m_eq, int m_in, const QpOptions& options)
      : n(n),
        m_eq(m_eq),
        m_in(m_in),
        options(options),
        shifted_b_eq(m_eq),
        shifted_b_in(m_in),
        shifted_lower(n),
        shifted_upper(n),
        z(n),
        residual(n),
        equality_values(m_eq),
        slack(m_in),
        stationarity(n),
        lambda(Eigen::VectorXd::Zero(m_eq)),
        mu(Eigen::VectorXd::Zero(m_in + 2 * n)),
        fit_matrix(n, m_eq + m_in),
        fit_rhs(n),
        fit_solution(m_eq + m_in),
        fit_qr(n, m_eq + m_in),
        inequality_active(static_cast<std::size_t>(m_in)),
        bound_state(static_cast<std::size_t>(n)) {
    problem.target = Eigen::VectorXd::Zero(n);
    problem.A_eq = Eigen::MatrixXd::Zero(m_eq, n);
    problem.b_eq = Eigen::VectorXd::Zero(m_eq);
    problem.A_in = Eigen::MatrixXd::Zero(m_in, n);
    problem.b_in = Eigen::VectorXd::Zero(m_in);
    problem.lower = Eigen::VectorXd::Constant(n, -kInf);
    problem.upper = Eigen::VectorXd::Constant(n, kInf);
  }

  ~Impl() {
    if (opt != nullptr) nlopt_destroy(opt);
  }

  void CheckSetup(nlopt_result code, const char* call) const {
    if (code == NLOPT_SUCCESS) return;
    const char* detail = opt != nullptr ? nlopt_get_errmsg(opt) : nullptr;
    throw std::runtime_error(std::string("LeastDistanceQpSolver: ") + call + " failed with " +
                             NloptCodeName(code) + (detail != nullptr ? ": " : "") +
                             (detail != nullptr ? detail : ""));
  }

  void CreateNlopt() {
    opt = nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(n));
    if (opt == nullptr) throw std::runtime_error("LeastDistanceQpSolver: nlopt_create failed");
    CheckSetup(nlopt_set_min_objective(opt, &Impl::Objective, this), "nlopt_set_min_objective");
    // NLopt copies the tolerance arrays.
    if (m_eq > 0) {
      const std::vector<double> tolerances(static_cast<std::size_t>(m_eq), options.tolerance);
      CheckSetup(nlopt_add_equality_mconstraint(opt, static_cast<unsigned>(m_eq), &Impl::Equalities,
                                                this, tolerances.data()),
                 "nlopt_add_equality_mconstraint");
    }
    if (m_in > 0) {
      const std::vector<double> tolerances(static_cast<std::size_t>(m_in), options.tolerance);
      CheckSetup(nlopt_add_inequality_mconstraint(opt, static_cast<unsigned>(m_in),
                                                  &Impl::Inequalities, this, tolerances.data()),
                 "nlopt_add_inequality_mconstraint");
    }
    CheckSetup(nlopt_set_xtol_rel(opt, options.tolerance), "nlopt_set_xtol_rel");
    CheckSetup(nlopt_set_ftol_abs(opt, options.tolerance), "nlopt_set_ftol_abs");
    CheckSetup(nlopt_set_maxeval(opt, options.max_iterations), "nlopt_set_maxeval");
  }

  // NLopt callbacks; data is the Impl. They only map NLopt's arrays: no allocation.
  static double Objective(unsigned dimension, const double* x, double* grad, void* data);
  static void Equalities(unsigned m, double* result, unsigned dimension, const double* x,
                         double* grad, void* data);
  static void Inequalities(unsigned m, double* result, unsigned dimension, const double* x,
                           double* grad, void* data);

  // Empty if the problem's data are valid, else what is wrong with them.
  std::string InvalidData() const;
  // Fills the residuals of result and the multipliers at y.
  void CheckKkt(const Eigen::Ref<const Eigen::VectorXd>& y, QpResult& result);
  // Least-squares lambda and mu_in on the current active set, into lambda, mu and stationarity.
  void FitMultipliers();

  const int n;
  const int m_eq;
  const int m_in;
  const QpOptions options;
  QpProblem problem;
  nlopt_opt opt = nullptr;
  int evaluations = 0;

  // NLopt works on z = y - y_d, with the constraints shifted to match: the unknown is then the
  // correction the constraints force on the target, typically far smaller than y_d itself (the
  // controller's scaled gravity entries are ~2e5), so that SLSQP's absolute accuracy is good
  // relative to what it solves for. Sized in the constructor.
  Eigen::VectorXd shifted_b_eq, shifted_b_in, shifted_lower, shifted_upper, z;
  double scale = 1.0;

  // KKT check workspace, all sized in the constructor.
  Eigen::VectorXd residual;         // y - y_d.
  Eigen::VectorXd equality_values;  // A_eq y - b_eq.
  Eigen::VectorXd slack;            // b_in - A_in y.
  Eigen::VectorXd stationarity;     // y - y_d + A_eq^T lambda + A_in^T mu_in.
  Eigen::VectorXd lambda;
  Eigen::VectorXd mu;          // [mu_in; mu_lower; mu_upper].
  Eigen::MatrixXd fit_matrix;  // [A_eq^T, A_in^T of the active rows], rows at a bound zeroed.
  Eigen::VectorXd fit_rhs;
  Eigen::VectorXd fit_solution;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> fit_qr;
  std::vector<unsigned char> inequality_active;
  std::vector<unsigned char> bound_state;  // BoundState of each variable.
};

double LeastDistanceQpSolver::Impl::Objective(unsigned dimension, const double* x, double* grad,
                                              void* data) {
  Impl& self = *static_cast<Impl*>(data);
  ++self.evaluations;
  const Eigen::Map<const Eigen::VectorXd> z(x, dimension);
  if (grad != nullptr) Eigen::Map<Eigen::VectorXd>(grad, dimension) = z;
  return 0.5 * z.squaredNorm();
}

namespace {

// c(z) = A z - b and its gradient A (row-major for NLopt), on NLopt's raw arrays.
void linearConstraint(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, unsigned m,
                      double* result, unsigned dimension, const double* x, double* grad) {
  const Eigen::Map<const Eigen::VectorXd> z(x, dimension);
  Eigen::Map<Eigen::VectorXd> values(result, m);
  values.noalias() = A * z;
  values -= b;
  if (grad != nullptr) RowMajorMatrixMap(grad, m, dimension) = A;
}

}  // namespace

void LeastDistanceQpSolver::Impl::Equalities(unsigned m, double* result, unsigned dimension,
                                             const double* x, double* grad, void* data) {
  const Impl& self = *static_cast<const Impl*>(data);
  linearConstraint(self.problem.A_eq, self.shifted_b_eq, m, result, dimension, x, grad);
}

// NLopt's form is c(z) <= 0: c = A_in z - b_in'.
void LeastDistanceQpSolver::Impl::Inequalities(unsigned m, double* result, unsigned dimension,
                                               const double* x, double* grad, void* data) {
  const Impl& self = *static_cast<const Impl*>(data);
  linearConstraint(self.problem.A_in, self.shifted_b_in, m, result, dimension, x, grad);
}

std::string LeastDistanceQpSolver::Impl::InvalidData() const {
  std::string message = NonFiniteEntry(problem.target, "target");
  if (message.empty()) message = NonFiniteEntry(problem.A_eq, "A_eq");
  if (message.empty()) message = NonFiniteEntry(problem.b_eq, "b_eq");
  if (message.empty()) message = NonFiniteEntry(problem.A_in, "A_in");
  if (message.empty()) message = NonFiniteEntry(problem.b_in, "b_in");
  if (!message.empty()) return message;
  for (int j = 0; j < n; ++j) {
    const double lower = problem.lower(j);
    const double upper = problem.upper(j);
    if (std::isnan(lower) || lower == kInf) {
      return Format("invalid value %g in lower[%d] (NaN or +inf)", lower, j);
    }
    if (std::isnan(upper) || upper == -kInf) {
      return Format("invalid value %g in upper[%d] (NaN or -inf)", upper, j);
    }
    if (lower > upper) {
      return Format("infeasible bounds: lower[%d] = %.17g > upper[%d] = %.17g", j, lower, j, upper);
    }
  }
  return {};
}

void LeastDistanceQpSolver::Impl::FitMultipliers() {
  const int columns = m_eq + m_in;
  fit_solution.setZero();
  if (columns > 0) {
    fit_matrix.setZero();
    for (int i = 0; i < m_eq; ++i) fit_matrix.col(i) = problem.A_eq.row(i).transpose();
    for (int i = 0; i < m_in; ++i) {
      if (inequality_active[i]) fit_matrix.col(m_eq + i) = problem.A_in.row(i).transpose();
    }
    // A variable at a bound has its own multiplier, which satisfies its row exactly: the row
    // leaves the fit.
    fit_rhs = -residual;
    for (int j = 0; j < n; ++j) {
      if (bound_state[j] != kFree) {
        fit_matrix.row(j).setZero();
        fit_rhs(j) = 0.0;
      }
    }
    fit_qr.compute(fit_matrix);
    const Eigen::MatrixXd& qr = fit_qr.matrixQR();
    const Eigen::Index size = std::min<Eigen::Index>(n, columns);
    const double threshold = kRankThreshold * fit_qr.maxPivot();
    Eigen::Index rank = 0;
    while (rank < size && std::abs(qr(rank, rank)) > threshold) ++rank;
    // The basic least-squares solution: Q^T rhs, then R's leading rank x rank triangle.
    double workspace = 0.0;
    for (Eigen::Index k = 0; k < rank; ++k) {
      fit_rhs.tail(n - k).applyHouseholderOnTheLeft(qr.col(k).tail(n - k - 1), fit_qr.hCoeffs()(k),
                                                    &workspace);
    }
    qr.topLeftCorner(rank, rank).triangularView<Eigen::Upper>().solveInPlace(fit_rhs.head(rank));
    const auto& permutation = fit_qr.colsPermutation().indices();
    for (Eigen::Index k = 0; k < rank; ++k) fit_solution(permutation(k)) = fit_rhs(k);
  }
  lambda = fit_solution.head(m_eq);
  mu.head(m_in) = fit_solution.tail(m_in);
  stationarity = residual;
  stationarity.noalias() += problem.A_eq.transpose() * lambda;
  stationarity.noalias() += problem.A_in.transpose() * mu.head(m_in);
}

void LeastDistanceQpSolver::Impl::CheckKkt(const Eigen::Ref<const Eigen::VectorXd>& y,
                                           QpResult& result) {
  const double active_slack = options.kkt_tolerance;
  residual = y - problem.target;
  equality_values.noalias() = problem.A_eq * y;
  equality_values -= problem.b_eq;
  slack = problem.b_in;
  slack.noalias() -= problem.A_in * y;

  result.equality_residual = m_eq > 0 ? equality_values.cwiseAbs().maxCoeff() : 0.0;
  double violation = 0.0;
  for (int i = 0; i < m_in; ++i) {
    violation = std::max(violation, -slack(i));
    inequality_active[i] = slack(i) <= active_slack;
  }
  for (int j = 0; j < n; ++j) {
    const double above_lower = y(j) - problem.lower(j);
    const double below_upper = problem.upper(j) - y(j);
    violation = std::max({violation, -above_lower, -below_upper});
    bound_state[j] = static_cast<unsigned char>((above_lower <= active_slack ? kAtLower : kFree) |
                                                (below_upper <= active_slack ? kAtUpper : kFree));
  }
  result.inequality_violation = violation;

  // Fit, then drop the constraint whose multiplier has the worst wrong sign and fit again, until
  // no sign is wrong. Each pass drops one, so this ends.
  for (int pass = 0; pass <= m_in + n; ++pass) {
    FitMultipliers();
    double worst = 0.0;
    int worst_inequality = -1;
    int worst_bound = -1;
    for (int i = 0; i < m_in; ++i) {
      if (inequality_active[i] && -mu(i) > worst) {
        worst = -mu(i);
        worst_inequality = i;
        worst_bound = -1;
      }
    }
    for (int j = 0; j < n; ++j) {
      // The bound multipliers make row j of the stationarity residual zero: mu_upper - mu_lower
      // = -stationarity(j).
      const double wrong_sign = bound_state[j] == kAtLower   ? -stationarity(j)
                                : bound_state[j] == kAtUpper ? stationarity(j)
                                                             : 0.0;
      if (wrong_sign > worst) {
        worst = wrong_sign;
        worst_inequality = -1;
        worst_bound = j;
      }
    }
    if (worst_inequality >= 0) {
      inequality_active[worst_inequality] = 0;
    } else if (worst_bound >= 0) {
      bound_state[worst_bound] = kFree;
    } else {
      break;
    }
  }

  double stationarity_residual = 0.0;
  double complementarity = 0.0;
  for (int i = 0; i < m_in; ++i) {
    if (!inequality_active[i]) mu(i) = 0.0;
    complementarity = std::max(complementarity, std::abs(mu(i) * slack(i)));
  }
  for (int j = 0; j < n; ++j) {
    double& mu_lower = mu(m_in + j);
    double& mu_upper = mu(m_in + n + j);
    mu_lower = 0.0;
    mu_upper = 0.0;
    if (bound_state[j] == kFree) {
      stationarity_residual = std::max(stationarity_residual, std::abs(stationarity(j)));
      continue;
    }
    const double net = -stationarity(j);  // mu_upper - mu_lower.
    if (net > 0.0) {
      mu_upper = net;
      complementarity = std::max(complementarity, std::abs(mu_upper * (problem.upper(j) - y(j))));
    } else {
      mu_lower = -net;
      complementarity = std::max(complementarity, std::abs(mu_lower * (y(j) - problem.lower(j))));
    }
  }
  result.stationarity_residual = stationarity_residual;
  result.complementarity = complementarity;
}

LeastDistanceQpSolver::LeastDistanceQpSolver(int n, int m_eq, int m_in, const QpOptions& options) {
  RequireValidSetup(n, m_eq, m_in, options);
  impl_ = std::make_unique<Impl>(n, m_eq, m_in, options);
  impl_->CreateNlopt();
}

LeastDistanceQpSolver::~LeastDistanceQpSolver() = default;

QpProblem& LeastDistanceQpSolver::problem() {
  return impl_->problem;
}
const QpProblem& LeastDistanceQpSolver::problem() const {
  return impl_->problem;
}

QpResult LeastDistanceQpSolver::solve(Eigen::Ref<Eigen::VectorXd> y) {
  Impl& self = *impl_;
  const QpProblem& problem = self.problem;
  const int n = self.n;
  RequireSize(y, n, 1, "y");
  RequireSize(problem.target, n, 1, "target");
  RequireSize(problem.A_eq, self.m_eq, n, "A_eq");
  RequireSize(problem.b_eq, self.m_eq, 1, "b_eq");
  RequireSize(problem.A_in, self.m_in, n, "A_in");
  RequireSize(problem.b_in, self.m_in, 1, "b_in");
  RequireSize(problem.lower, n, 1, "lower");
  RequireSize(problem.upper, n, 1, "upper");

  self.lambda.setZero();
  self.mu.setZero();
  QpResult result;
  result.equality_residual = kInf;
  result.inequality_violation = kInf;
  result.stationarity_residual = kInf;
  result.complementarity = kInf;
  std::string invalid = self.InvalidData();
  if (!invalid.empty()) {
    result.status = QpStatus::kFailed;
    result.message = std::move(invalid);
    return result;
  }

  if (!y.allFinite()) y = problem.target;
  y = y.cwiseMax(problem.lower).cwiseMin(problem.upper);
  self.shifted_b_eq = problem.b_eq;
  self.shifted_b_eq.noalias() -= problem.A_eq * problem.target;
  self.shifted_b_in = problem.b_in;
  self.shifted_b_in.noalias() -= problem.A_in * problem.target;
  self.shifted_lower = problem.lower - problem.target;  // infinite bounds stay infinite
  self.shifted_upper = problem.upper - problem.target;
  self.z = y - problem.target;
  // Scale the shifted problem to O(1) (exact: it is homogeneous in z, b', bounds').
  double scale = 1.0;
  if (self.m_eq > 0) scale = std::max(scale, self.shifted_b_eq.cwiseAbs().maxCoeff());
  if (self.m_in > 0) scale = std::max(scale, self.shifted_b_in.cwiseAbs().maxCoeff());
  self.scale = scale;
  self.shifted_b_eq /= scale;
  self.shifted_b_in /= scale;
  self.shifted_lower /= scale;
  self.shifted_upper /= scale;
  self.z /= scale;
  nlopt_result code = nlopt_set_lower_bounds(self.opt, self.shifted_lower.data());
  if (code == NLOPT_SUCCESS) code = nlopt_set_upper_bounds(self.opt, self.shifted_upper.data());
  if (code != NLOPT_SUCCESS) {
    result.status = QpStatus::kFailed;
    result.nlopt_code = code;
    result.message = "setting the bounds failed with " + NloptCodeName(code);
    return result;
  }

  self.evaluations = 0;
  double objective = kInf;
  code = nlopt_optimize(self.opt, self.z.data(), &objective);
  y = scale * self.z + problem.target;
  result.nlopt_code = code;
  result.iterations = self.evaluations;
  self.CheckKkt(y, result);

  const double tolerance = self.options.kkt_tolerance;
  const bool feasible =
      result.equality_residual <= tolerance && result.inequality_violation <= tolerance;
  // Complementarity is a product of a multiplier and a slack: judged relative to the largest
  // multiplier (in the controller's scaled units they reach ~1e5 with slacks at rounding level).
  const double multiplier_scale = 1.0 + (self.mu.size() > 0 ? self.mu.cwiseAbs().maxCoeff() : 0.0);
  const bool kkt_holds = feasible && result.stationarity_residual <= tolerance &&
                         result.complementarity <= tolerance * multiplier_scale;
  // NLOPT_ROUNDOFF_LIMITED often comes at a good point: the KKT check decides.
  const bool returned =
      (code > 0 && code != NLOPT_MAXEVAL_REACHED && code != NLOPT_MAXTIME_REACHED) ||
      code == NLOPT_ROUNDOFF_LIMITED;
  if (returned && kkt_holds) {
    result.status = QpStatus::kSolved;
    return result;
  }

  const char* detail = nlopt_get_errmsg(self.opt);
  const std::string nlopt_part = "NLopt returned " + NloptCodeName(code) +
                                 (detail != nullptr ? std::string(" (") + detail + ")" : "") +
                                 " after " + std::to_string(result.iterations) + " evaluations";
  if (!feasible) {
    result.status = QpStatus::kFailed;
    result.message = Format(
                         "no feasible point found (infeasible problem?): max |A_eq y - b_eq| = "
                         "%.3g, max inequality/bound violation = %.3g; ",
                         result.equality_residual, result.inequality_violation) +
                     nlopt_part;
  } else if (returned) {
    result.status = QpStatus::kInaccurate;
    result.message =
        nlopt_part + Format(
                         ", but the KKT check failed: stationarity %.3g, "
                         "complementarity %.3g (tolerance %.3g)",
                         result.stationarity_residual, result.complementarity, tolerance);
  } else {
    result.status = QpStatus::kFailed;
    result.message = nlopt_part;
  }
  return result;
}

const Eigen::VectorXd& LeastDistanceQpSolver::equalityMultipliers() const {
  return impl_->lambda;
}
const Eigen::VectorXd& LeastDistanceQpSolver::inequalityMultipliers() const {
  return impl_->mu;
}

int LeastDistanceQpSolver::numVariables() const {
  return impl_->n;
}
int LeastDistanceQpSolver::numEqualities() const {
  return impl_->m_eq;
}
int LeastDistanceQpSolver::numInequalities() const {
  return impl_->m_in;
}
const QpOptions& LeastDistanceQpSolver::options() const {
  return impl_->options;
}

}  // namespace vh
