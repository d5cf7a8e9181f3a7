// Recursive Newton-Euler: inverse dynamics tau = M(q) a + C(q, v) v + g(q).
#pragma once

#include "dynamics/kinematics.hpp"

namespace vh {

// data.tau; also data.v, data.a (with the gravity bias), data.f.
const Eigen::VectorXd& rnea(const Model& model, Data& data, const ConfigRef& q, const ConfigRef& v,
                            const ConfigRef& a);
// data.nle = C(q, v) v + g(q).
const Eigen::VectorXd& nonLinearEffects(const Model& model, Data& data, const ConfigRef& q,
                                        const ConfigRef& v);
// data.g = g(q) = dV/dq.
const Eigen::VectorXd& computeGeneralizedGravity(const Model& model, Data& data,
                                                 const ConfigRef& q);

}  // namespace vh
