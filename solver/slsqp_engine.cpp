#include "solver/slsqp_engine.hpp"

#include <nlopt.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace vh {
namespace {

using RowMajorMatrixMap =
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;

std::string codeName(int code) {
  const char* name = nlopt_result_to_string(static_cast<nlopt_result>(code));
  return name != nullptr ? name : "unknown NLopt code " + std::to_string(code);
}

void checkSetup(nlopt_opt opt, nlopt_result code, const char* call) {
  if (code == NLOPT_SUCCESS) return;
  const char* detail = opt != nullptr ? nlopt_get_errmsg(opt) : nullptr;
  throw std::runtime_error(std::string("LeastDistanceQpSolver (SLSQP): ") + call + " failed with " +
                           codeName(code) + (detail != nullptr ? ": " : "") +
                           (detail != nullptr ? detail : ""));
}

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

SlsqpEngine::SlsqpEngine(int n, int m_eq, int m_in, const QpOptions& options)
    : shifted_(n, m_eq, m_in), z_(n) {
  opt_ = nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(n));
  if (opt_ == nullptr) throw std::runtime_error("LeastDistanceQpSolver: nlopt_create failed");
  try {
    checkSetup(opt_, nlopt_set_min_objective(opt_, &SlsqpEngine::objective, this),
               "nlopt_set_min_objective");
    // NLopt copies the tolerance arrays.
    if (m_eq > 0) {
      const std::vector<double> tolerances(static_cast<std::size_t>(m_eq), options.tolerance);
      checkSetup(opt_,
                 nlopt_add_equality_mconstraint(opt_, static_cast<unsigned>(m_eq),
                                                &SlsqpEngine::equalities, this, tolerances.data()),
                 "nlopt_add_equality_mconstraint");
    }
    if (m_in > 0) {
      const std::vector<double> tolerances(static_cast<std::size_t>(m_in), options.tolerance);
      checkSetup(
          opt_,
          nlopt_add_inequality_mconstraint(opt_, static_cast<unsigned>(m_in),
                                           &SlsqpEngine::inequalities, this, tolerances.data()),
          "nlopt_add_inequality_mconstraint");
    }
    checkSetup(opt_, nlopt_set_xtol_rel(opt_, options.tolerance), "nlopt_set_xtol_rel");
    checkSetup(opt_, nlopt_set_ftol_abs(opt_, options.tolerance), "nlopt_set_ftol_abs");
    checkSetup(opt_, nlopt_set_maxeval(opt_, options.max_iterations), "nlopt_set_maxeval");
  } catch (...) {
    nlopt_destroy(opt_);
    throw;
  }
}

SlsqpEngine::~SlsqpEngine() {
  nlopt_destroy(opt_);
}

double SlsqpEngine::objective(unsigned dimension, const double* x, double* grad, void* data) {
  SlsqpEngine& self = *static_cast<SlsqpEngine*>(data);
  ++self.evaluations_;
  const Eigen::Map<const Eigen::VectorXd> z(x, dimension);
  if (grad != nullptr) Eigen::Map<Eigen::VectorXd>(grad, dimension) = z;
  return 0.5 * z.squaredNorm();
}

void SlsqpEngine::equalities(unsigned m, double* result, unsigned dimension, const double* x,
                             double* grad, void* data) {
  const SlsqpEngine& self = *static_cast<const SlsqpEngine*>(data);
  linearConstraint(self.problem_->A_eq, self.shifted_.b_eq, m, result, dimension, x, grad);
}

// NLopt's form is c(z) <= 0: c = A_in z - b_in'.
void SlsqpEngine::inequalities(unsigned m, double* result, unsigned dimension, const double* x,
                               double* grad, void* data) {
  const SlsqpEngine& self = *static_cast<const SlsqpEngine*>(data);
  linearConstraint(self.problem_->A_in, self.shifted_.b_in, m, result, dimension, x, grad);
}

bool SlsqpEngine::converged(int code) {
  // NLOPT_ROUNDOFF_LIMITED often comes at a good point: the KKT check decides.
  return (code > 0 && code != NLOPT_MAXEVAL_REACHED && code != NLOPT_MAXTIME_REACHED) ||
         code == NLOPT_ROUNDOFF_LIMITED;
}

QpEngineOutcome SlsqpEngine::solve(const QpProblem& problem, Eigen::Ref<Eigen::VectorXd> y,
                                   const Eigen::VectorXi& working_set_in,
                                   Eigen::VectorXi& working_set_out) {
  working_set_out = working_set_in;
  QpEngineOutcome outcome;
  shifted_.assign(problem);
  shifted_.fromOriginal(problem, y, z_);
  nlopt_result code = nlopt_set_lower_bounds(opt_, shifted_.lower.data());
  if (code == NLOPT_SUCCESS) code = nlopt_set_upper_bounds(opt_, shifted_.upper.data());
  if (code != NLOPT_SUCCESS) {
    outcome.code = code;
    return outcome;
  }
  problem_ = &problem;
  evaluations_ = 0;
  double value = std::numeric_limits<double>::infinity();
  code = nlopt_optimize(opt_, z_.data(), &value);
  problem_ = nullptr;
  shifted_.toOriginal(problem, z_, y);
  outcome.code = code;
  outcome.iterations = evaluations_;
  outcome.converged = converged(code);
  return outcome;
}

std::string SlsqpEngine::describe(const QpEngineOutcome& outcome) const {
  const char* detail = nlopt_get_errmsg(opt_);
  return "NLopt returned " + codeName(outcome.code) +
         (detail != nullptr ? std::string(" (") + detail + ")" : "") + " after " +
         std::to_string(outcome.iterations) + " evaluations";
}

}  // namespace vh
