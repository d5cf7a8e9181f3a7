#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "solver/ode_system.hpp"

namespace vh {

struct IntegratorOptions {
  double rtol = 1e-6;
  double atol = 1e-8;
  Eigen::VectorXd atol_vector;  // Per-component absolute tolerances; empty = use the scalar atol.
  long max_steps = 20000;       // Per advance() call.
  double max_step = 0.0;        // 0 = no limit.
  double initial_step = 0.0;    // 0 = CVODE's estimate.
  int max_order = 5;            // BDF order, 1..5.
  int lsetup_frequency = 0;     // Steps between linear solver setups; 0 = CVODE's default.
  int jac_eval_frequency = 0;   // Steps between Jacobian evaluations; 0 = CVODE's default.
  // Relative change of gamma = h * (BDF coefficient) that triggers a new Newton matrix
  // (CVodeSetDeltaGammaMaxLSetup); 0 = CVODE's default (0.3).
  double delta_gamma_max = 0.0;
};

// Cumulative counters since construction, summed over every reset().
struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;  // Including those for difference-quotient Jacobians.
  long jacobian_evaluations = 0;
  long linear_setups = 0;
  long newton_iterations = 0;
  long newton_convergence_failures = 0;
  long error_test_failures = 0;
  int last_order = 0;
  double last_step = 0.0;
};

struct IntegrationStatus {
  bool ok = true;
  int flag = 0;         // CVODE's return flag.
  std::string message;  // CVODE's flag name and the error message it reported.
  double t_reached = 0.0;
};

// Variable-order BDF integration with CVODE (Newton iteration, dense direct linear solver).
// Everything SUNDIALS needs is created once, in the constructor; advance() does not allocate.
// Nothing is printed: CVODE's error messages go into the returned status. One instance must not
// be used from two threads at once, but instances are independent (each has its own SUNContext).
class CvodeIntegrator {
 public:
  // Throws std::runtime_error if the options are invalid or SUNDIALS cannot be set up.
  CvodeIntegrator(OdeSystem& system, const IntegratorOptions& options);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Starts a new integration from y(t0) = y0, forgetting the step history and any stored error.
  // Must be called before the first advance(). Throws std::invalid_argument for a wrong size or
  // non-finite values.
  void reset(double t0, const Eigen::Ref<const Eigen::VectorXd>& y0);

  // Integrates forward to exactly t_out, never evaluating f beyond it, and writes y(t_out) into y.
  // On failure, y and status.t_reached are the farthest point reached. A non-finite derivative is
  // a recoverable failure (CVODE retries with a smaller step); one that persists in time ends the
  // integration with CV_REPTD_RHSFUNC_ERR and "non-finite" in the message.
  IntegrationStatus advance(double t_out, Eigen::Ref<Eigen::VectorXd> y);
  // The same, but the steps head for t_stop >= t_out (none passes it) and y(t_out) is
  // interpolated: stopping at intermediate points does not change the steps taken, so output
  // points between two input changes do not change the solution.
  IntegrationStatus advance(double t_out, double t_stop, Eigen::Ref<Eigen::VectorXd> y);

  // The first step after the next reset(); 0 lets CVODE estimate it. Throws
  // std::invalid_argument if negative or not finite.
  void setInitialStep(double h);

  // Scalar tolerances from now on (replaces atol_vector). Throws std::runtime_error if invalid.
  void setTolerances(double rtol, double atol);

  const IntegratorStats& stats() const;
  // Diagnostics of the last step: CVODE's estimated local error of each component times its
  // error weight (a component above 1 fails the error test), written into `out` (allocates a
  // scratch vector: not for the loop).
  void weightedLocalErrors(Eigen::Ref<Eigen::VectorXd> out) const;
  double time() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vh
