// The least-distance QP through NLopt's SLSQP (NLOPT_LD_SLSQP), whose BFGS model starts at, and
// for this objective stays at, the exact Hessian (the identity): from any start point its first
// QP subproblem is the whole problem, so it converges in a few evaluations. It works on the
// shifted and scaled problem of solver/shifted_qp.hpp.
#pragma once

#include <Eigen/Core>

#include "solver/least_distance_qp_engine.hpp"
#include "solver/shifted_qp.hpp"

struct nlopt_opt_s;

namespace vh {

// The nlopt_opt and the constraint callbacks' data are set up in the constructor; NLopt's SLSQP
// still mallocs its own work array once per nlopt_optimize call. The working set is not used:
// solve() copies it through unchanged.
class SlsqpEngine final : public LeastDistanceQpEngine {
 public:
  // Throws std::runtime_error if NLopt cannot be set up.
  SlsqpEngine(int n, int m_eq, int m_in, const QpOptions& options);
  ~SlsqpEngine() override;
  SlsqpEngine(const SlsqpEngine&) = delete;
  SlsqpEngine& operator=(const SlsqpEngine&) = delete;

  QpEngineOutcome solve(const QpProblem& problem, Eigen::Ref<Eigen::VectorXd> y,
                        const Eigen::VectorXi& working_set_in,
                        Eigen::VectorXi& working_set_out) override;
  std::string describe(const QpEngineOutcome& outcome) const override;

  // Whether an nlopt_result code says NLopt returned a point it calls a solution.
  static bool converged(int code);

 private:
  // NLopt callbacks; data is the engine. They only map NLopt's arrays: no allocation.
  static double objective(unsigned dimension, const double* x, double* grad, void* data);
  static void equalities(unsigned m, double* result, unsigned dimension, const double* x,
                         double* grad, void* data);
  static void inequalities(unsigned m, double* result, unsigned dimension, const double* x,
                           double* grad, void* data);

  nlopt_opt_s* opt_ = nullptr;
  const QpProblem* problem_ = nullptr;  // during solve(), for the callbacks
  ShiftedQp shifted_;
  Eigen::VectorXd z_;
  int evaluations_ = 0;
};

}  // namespace vh
