// The energy-based motion constraint (ROBIO 2011, eq. 13-17), generalized to orientation
// potentials and to N priority levels: docs/energy_bound.md derives it and numbers the
// equations cited here (EB-1 ...).
#pragma once

#include <array>
#include <limits>

#include <Eigen/Core>

#include "control/priority_levels.hpp"

namespace vh {

using LevelVector = Eigen::Matrix<double, kMaxPriorityLevels, 1>;
using TaskVector = Eigen::Matrix<double, kBoundedTaskCount, 1>;

// Each bounded task's elastic potential at its original target, and the largest it may reach
// (its admissible domain: 1/2 k_com r^2 for the CoM, 1/2 k_waist theta_max^2 for the waist;
// infinity for a task without one).
struct TaskEnergies {
  std::array<double, kBoundedTaskCount> U{};
  std::array<double, kBoundedTaskCount> U_max{};
  TaskEnergies() { U_max.fill(std::numeric_limits<double>::infinity()); }
};

struct MotionConstraintResult {
  // Per level k = 1..kMaxPriorityLevels (entry k - 1); levels beyond the last used one hold no
  // task: alpha 1, theta and bound those of the last.
  LevelVector level_U = LevelVector::Zero();              // sum of the level's U at its targets
  LevelVector level_U_constrained = LevelVector::Zero();  // ... shrunk: alpha_k^2 U_k
  LevelVector level_theta = LevelVector::Zero();  // Theta_k = E + sum_{i<=k} alpha_i^2 U_i (EB-6)
  LevelVector level_bound = LevelVector::Zero();  // B_k = U^max_k - Theta_k, left below k (EB-7)
  LevelVector level_alpha = LevelVector::Ones();  // alpha_k (EB-8); alpha_1 = 1
  int levels = 1;                                 // the highest level that holds a task
  TaskVector task_alpha = TaskVector::Ones();     // each task's alpha (1 outside the bound)

  // The paper's figures (two levels: exactly its eq. 13-17).
  double U_com = 0.0;              // 1/2 k_com |X_com^d - X_com|^2
  double U_com_max = 0.0;          // 1/2 k_com r^2
  double theta1 = 0.0;             // Theta_1 (eq. 14)
  double bound = 0.0;              // B_1 = U^max_1 - Theta_1 (eq. 15)
  double U_low = 0.0;              // sum of the levels below 1 at the original targets (eq. 13)
  double U_low_constrained = 0.0;  // ... at the shrunk targets
  double alpha = 1.0;              // the smallest alpha_k (two levels: the paper's one alpha)
  bool active = false;             // some alpha_k < 1
};

// Level by level from the top: Theta_k, B_k and alpha_k (EB-6 to EB-8). A level whose potentials
// exceed the energy left above it, B_{k-1}, is shrunk by alpha_k = sqrt(max(B_{k-1}, 0) / U_k);
// all of its potentials zero means its tasks are done: alpha_k = 1. `enabled` false: every
// alpha is 1, the figures are still computed. The levels must pass taskLevelsError.
MotionConstraintResult motionConstraint(double kinetic_energy, const TaskEnergies& energies,
                                        const TaskLevels& levels, bool enabled);

// X~ = X + alpha (X^d - X) (eq. 17).
inline Eigen::Vector3d shrunkTarget(const Eigen::Vector3d& position, const Eigen::Vector3d& target,
                                    double alpha) {
  return position + alpha * (target - position);
}

}  // namespace vh
