// Joint-space posture spring-damper: tau = Kp (theta_ref - theta) - Kd theta_dot.
#pragma once

#include <Eigen/Core>

#include "multibody/data.hpp"
#include "multibody/model.hpp"

namespace vh {

struct JointPostureGains {
  Eigen::VectorXd stiffness;  // N m / rad, per joint
  Eigen::VectorXd damping;    // N m s / rad, per joint
};

// Gains that give each joint, alone, the natural frequency `frequency` (rad/s) and damping
// ratio `damping_ratio` with the inertia it sees in the free-floating body, 1 / (M^-1(q))_ii.
// Scaling by the inertia keeps the light distal joints (wrists, toes) as well damped as the hips
// under a sampled (zero-order hold) controller. Setup-time function: it allocates.
JointPostureGains postureGainsFromInertia(const Model& model, Data& data, const Eigen::VectorXd& q,
                                          double frequency, double damping_ratio);

// tau = Kp (theta_ref - theta) - Kd theta_dot for the nv - 6 joints; q, v full.
void jointPostureTorque(const JointPostureGains& gains,
                        const Eigen::Ref<const Eigen::VectorXd>& theta_ref,
                        const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& v,
                        Eigen::Ref<Eigen::VectorXd> tau);

}  // namespace vh
