// Operations on the configuration space: the free-flyer root lives on SE(3), joints on R.
#pragma once

#include <random>

#include "dynamics/kinematics.hpp"

namespace vh {

// q_out = q (+) dv: the root moves along exp(dv_root) in its own frame (as Pinocchio's
// integrate), joint angles add. q_out may alias q.
void integrateConfiguration(const Model& model, const ConfigRef& q, const ConfigRef& dv,
                            Eigen::Ref<Eigen::VectorXd> q_out);

// SE(3) exponential of a body twist [v; w].
SE3 exp6(const Vector6& twist);
// SO(3) logarithm: the rotation vector of R.
Vector3 log3(const Matrix3& R);

// A configuration with joint angles uniform within their limits, a uniformly random unit
// quaternion and the root position uniform in [-1, 1]^3 (for tests and benchmarks).
Eigen::VectorXd randomConfiguration(const Model& model, std::mt19937_64& rng);

}  // namespace vh
