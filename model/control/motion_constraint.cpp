#include "control/motion_constraint.hpp"

#include <algorithm>
#include <cmath>

namespace vh {

MotionConstraintResult motionConstraint(double kinetic_energy, const TaskEnergies& energies,
                                        const TaskLevels& levels, bool enabled) {
  MotionConstraintResult r;
  r.levels = levelCount(levels);
  // Targets are constant over a period, so the integral of v^d grad U in Theta vanishes.
  double theta = kinetic_energy;
  double U_max_above = std::numeric_limits<double>::infinity();
  for (int k = 1; k <= kMaxPriorityLevels; ++k) {
    double U = 0.0, U_max = std::numeric_limits<double>::infinity();
    for (int t = 0; t < kBoundedTaskCount; ++t) {
      if (levels[t] != k) continue;
      U += energies.U[t];
      U_max = std::min(U_max, energies.U_max[t]);
    }
    double alpha = 1.0;
    // The top level is never shrunk; below it, eq. 16 violated: shrink (EB-8).
    if (k > 1) {
      const double left = r.level_bound[k - 2];
      if (enabled && U > left && U > 0.0) {
        alpha = std::sqrt(std::max(left, 0.0) / U);
        r.active = true;
      }
    }
    r.level_U[k - 1] = U;
    r.level_alpha[k - 1] = alpha;
    r.level_U_constrained[k - 1] = alpha * alpha * U;  // U is quadratic in the shrunk error
    theta += r.level_U_constrained[k - 1];             // EB-6 (eq. 14 for k = 1)
    U_max_above = std::min(U_max_above, U_max);
    r.level_theta[k - 1] = theta;
    r.level_bound[k - 1] = U_max_above - theta;  // EB-7 (eq. 15 for k = 1)
  }
  for (int t = 0; t < kBoundedTaskCount; ++t)
    r.task_alpha[t] = levels[t] == 0 ? 1.0 : r.level_alpha[levels[t] - 1];

  r.U_com = energies.U[static_cast<int>(BoundedTask::kCom)];
  r.U_com_max = energies.U_max[static_cast<int>(BoundedTask::kCom)];
  r.theta1 = r.level_theta[0];
  r.bound = r.level_bound[0];
  for (int k = 2; k <= kMaxPriorityLevels; ++k) {
    r.U_low += r.level_U[k - 1];
    r.U_low_constrained += r.level_U_constrained[k - 1];
  }
  r.alpha = r.level_alpha.minCoeff();
  return r;
}

}  // namespace vh
