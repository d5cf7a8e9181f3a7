#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

namespace vh {

// The whole-body controller's QP, already scaled so that its Hessian is the identity:
//
//   minimize 1/2 || y - target ||^2   subject to   A_eq y = b_eq,  A_in y <= b_in,
//                                                  lower <= y <= upper.
//
// The sizes are fixed when the solver is constructed (which sizes every array here); the caller
// overwrites the entries in place each control period and must not resize them.
struct QpProblem {
  Eigen::VectorXd target;  // y_d, n.
  Eigen::MatrixXd A_eq;    // m_eq x n.
  Eigen::VectorXd b_eq;    // m_eq.
  Eigen::MatrixXd A_in;    // m_in x n.
  Eigen::VectorXd b_in;    // m_in.
  Eigen::VectorXd lower;   // n, may hold -inf (the default: no bound).
  Eigen::VectorXd upper;   // n, may hold +inf (the default: no bound).
};

struct QpOptions {
  // NLopt's xtol_rel and ftol_abs, and the tolerance of every equality and inequality constraint
  // (how far NLopt lets a point violate one and still call it feasible).
  double tolerance = 1e-10;
  int max_iterations = 200;  // NLopt's maxeval: objective evaluations per solve().
  // Bound on every KKT measure of QpResult for kSolved; also the slack within which an inequality
  // or bound counts as active in the KKT check.
  double kkt_tolerance = 1e-6;
};

enum class QpStatus {
  kSolved,      // NLopt converged (or stopped at its roundoff limit) and the KKT check passed.
  kInaccurate,  // NLopt returned a feasible point but the KKT check failed.
  kFailed,      // Invalid data, an NLopt error, the evaluation limit, or no feasible point.
};

struct QpResult {
  QpStatus status = QpStatus::kFailed;
  int nlopt_code = 0;  // nlopt_result of nlopt_optimize; 0 if NLopt was not called.
  int iterations = 0;  // Objective evaluations by NLopt (each SLSQP iteration takes one or more).
  // The KKT check at the returned point (all absolute, in the QP's scaled units; +inf if NLopt
  // was not called):
  double equality_residual = 0.0;     // max |A_eq y - b_eq|.
  double inequality_violation = 0.0;  // max(0, max(A_in y - b_in), max(lower - y), max(y - upper)).
  // || (y - y_d) + A_eq^T lambda + A_in^T mu_in - mu_lower + mu_upper ||_inf, with the
  // multipliers of a least-squares fit on the active set; an inequality or bound whose multiplier
  // comes out negative is dropped from the active set and the fit redone, so a wrong sign shows up
  // here as an unexplained residual.
  double stationarity_residual = 0.0;
  // max over inequalities and bounds of |mu_i * slack_i|; kSolved needs it below
  // kkt_tolerance * (1 + max |mu|), the other measures below kkt_tolerance.
  double complementarity = 0.0;
  // Empty when kSolved (so that the control loop does not allocate); otherwise what went wrong.
  std::string message;
};

// NLopt works on the correction z = (y - y_d) / s with the constraints shifted and scaled to
// match (s the largest shifted right-hand side): without that, SLSQP stalled at points far from
// the optimum when y_d was ~1e5 and the correction ~1e4 (the controller's out-of-reach hands).
//
// Least-distance QP solved with NLopt's SLSQP (NLOPT_LD_SLSQP), whose BFGS model starts at, and
// for this objective stays at, the exact Hessian (the identity): from any start point its first
// QP subproblem is the whole problem, so it converges in a few evaluations.
//
// Everything is allocated in the constructor: the nlopt_opt, the problem, and the workspaces of
// the constraint callbacks and of the KKT check. solve() allocates nothing itself, apart from the
// message of a result that is not kSolved; NLopt's SLSQP mallocs its own work array once per
// nlopt_optimize call. No global state: instances are independent and may run in parallel
// threads, but one instance must not be used from two threads at once.
//
// The KKT check is our own (NLopt gives no multipliers): a column-pivoting Householder QR
// (Eigen::ColPivHouseholderQR on a preallocated n x (m_eq + m_in) matrix) fits lambda and mu_in
// in the least-squares sense on the active set, with the rows of variables at an active bound
// eliminated (each such row is satisfied exactly by its bound multiplier, which is then read off).
class LeastDistanceQpSolver {
 public:
  // Throws std::invalid_argument if n < 1, m_eq < 0, m_in < 0, m_eq > n (SLSQP's limit) or the
  // options are invalid, std::runtime_error if NLopt cannot be set up.
  LeastDistanceQpSolver(int n, int m_eq, int m_in, const QpOptions& options = {});
  ~LeastDistanceQpSolver();
  LeastDistanceQpSolver(const LeastDistanceQpSolver&) = delete;
  LeastDistanceQpSolver& operator=(const LeastDistanceQpSolver&) = delete;

  // Sized at construction: target = 0, A_eq, b_eq, A_in, b_in = 0, lower = -inf, upper = +inf.
  QpProblem& problem();
  const QpProblem& problem() const;

  // Solves problem() from the start point y (in: e.g. the last solution, moved into the bounds
  // first, and replaced by the target if it is not finite; out: the solution, or NLopt's best
  // point if it failed; unchanged if the data are invalid). Never throws for numerical trouble:
  // result.status says. NaN (or inf, except as a bound) in the problem, or lower > upper, gives
  // kFailed with a message naming the array. Throws std::invalid_argument if y or an array of
  // problem() no longer has the size fixed at construction.
  QpResult solve(Eigen::Ref<Eigen::VectorXd> y);

  // The multipliers of the last KKT check (zero before the first one, or if it was not reached):
  // lambda, m_eq entries, for A_eq y = b_eq (any sign);
  // mu, m_in + 2 n entries, all >= 0: [mu_in (A_in y <= b_in); mu_lower (lower <= y);
  // mu_upper (y <= upper)], so that y - y_d + A_eq^T lambda + A_in^T mu_in - mu_lower + mu_upper
  // is the stationarity residual. Inactive constraints have mu = 0.
  const Eigen::VectorXd& equalityMultipliers() const;
  const Eigen::VectorXd& inequalityMultipliers() const;

  int numVariables() const;
  int numEqualities() const;
  int numInequalities() const;
  const QpOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vh
