#pragma once

#include <Eigen/Core>

namespace vh {

// A first-order system y' = f(t, y), the interface an integrator drives.
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;

  virtual int dimension() const = 0;

  // ydot = f(t, y). Returns 0 on success, > 0 for a recoverable failure (the integrator retries
  // with a smaller step), < 0 for an unrecoverable one.
  virtual int derivative(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                         Eigen::Ref<Eigen::VectorXd> ydot) = 0;

  // Optional dense Jacobian df/dy, exact or approximate: CVODE's modified Newton iteration
  // converges with an approximation. Without it CVODE uses internal difference quotients.
  // Same return convention as derivative().
  virtual bool providesJacobian() const { return false; }
  virtual int jacobian(double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& /*y*/,
                       const Eigen::Ref<const Eigen::VectorXd>& /*ydot*/,
                       Eigen::Ref<Eigen::MatrixXd> /*J*/) {
    return -1;
  }
};

}  // namespace vh
