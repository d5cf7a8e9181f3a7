// Composite rigid body algorithm: the joint-space inertia matrix M(q).
#pragma once

#include "dynamics/kinematics.hpp"

namespace vh {

// data.M, full and symmetric; also data.oJ and data.oYcrb.
const Eigen::MatrixXd& crba(const Model& model, Data& data, const ConfigRef& q);

}  // namespace vh
