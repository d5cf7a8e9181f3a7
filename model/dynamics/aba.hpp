// Articulated-body algorithm: forward dynamics a = M(q)^-1 (tau - C(q, v) v - g(q)).
#pragma once

#include "dynamics/kinematics.hpp"

namespace vh {

// data.ddq; tau has nv entries (the root's six are generalized forces on the free flyer).
const Eigen::VectorXd& aba(const Model& model, Data& data, const ConfigRef& q, const ConfigRef& v,
                           const ConfigRef& tau);

}  // namespace vh
