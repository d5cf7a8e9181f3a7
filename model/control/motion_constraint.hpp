// The energy-based motion constraint of the low-priority tasks (ROBIO 2011, eq. 13-17).
#pragma once

#include <array>

#include <Eigen/Core>

namespace vh {

// One low-priority translational target: its current position, its target, its stiffness.
struct LowPriorityTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double stiffness = 0.0;
};

struct MotionConstraintResult {
  double U_com = 0.0;              // 1/2 k_com |X_com^d - X_com|^2
  double U_com_max = 0.0;          // 1/2 k_com r^2
  double theta1 = 0.0;             // E + U_com (eq. 14)
  double bound = 0.0;              // U_com_max - theta1 (eq. 15)
  double U_low = 0.0;              // sum of U_l at the original targets (eq. 13)
  double U_low_constrained = 0.0;  // ... at the shrunk targets
  double alpha = 1.0;              // the one shrink factor of all low-priority targets (eq. 17)
  bool active = false;             // alpha < 1
};

// Computes alpha from the kinetic energy E, the CoM's state and the low-priority potentials.
// `extra_low_potential` adds the low-priority potentials that are not translational targets
// (the posture spring). If the low-priority potentials exceed the bound, alpha =
// sqrt(max(B, 0) / sum U_l), else 1; all of them zero means the low tasks are done: alpha = 1.
MotionConstraintResult motionConstraint(double kinetic_energy, const Eigen::Vector3d& com,
                                        const Eigen::Vector3d& com_target, double com_kp,
                                        double radius, const LowPriorityTarget* low, int low_count,
                                        double extra_low_potential, bool enabled);

// X~ = X + alpha (X^d - X) (eq. 17).
inline Eigen::Vector3d shrunkTarget(const LowPriorityTarget& t, double alpha) {
  return t.position + alpha * (t.target - t.position);
}

}  // namespace vh
