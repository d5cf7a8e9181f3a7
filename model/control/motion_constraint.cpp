#include "control/motion_constraint.hpp"

#include <algorithm>
#include <cmath>

namespace vh {

MotionConstraintResult motionConstraint(double kinetic_energy, const Eigen::Vector3d& com,
                                        const Eigen::Vector3d& com_target, double com_kp,
                                        double radius, const LowPriorityTarget* low, int low_count,
                                        double extra_low_potential, bool enabled) {
  MotionConstraintResult r;
  r.U_com = 0.5 * com_kp * (com_target - com).squaredNorm();
  r.U_com_max = 0.5 * com_kp * radius * radius;  // isotropic K: the sphere of radius r
  // Targets are constant over a period, so the integral of v^d grad U in Theta1 vanishes.
  r.theta1 = kinetic_energy + r.U_com;  // eq. 14
  r.bound = r.U_com_max - r.theta1;     // eq. 15
  r.U_low = extra_low_potential;
  for (int l = 0; l < low_count; ++l)
    r.U_low += 0.5 * low[l].stiffness * (low[l].target - low[l].position).squaredNorm();
  if (enabled && r.U_low > r.bound && r.U_low > 0.0) {      // eq. 16 violated: shrink
    r.alpha = std::sqrt(std::max(r.bound, 0.0) / r.U_low);  // eq. 17, one alpha for all
    r.active = true;
  }
  r.U_low_constrained = r.alpha * r.alpha * r.U_low;  // U_l is quadratic in the shrunk error
  return r;
}

}  // namespace vh
