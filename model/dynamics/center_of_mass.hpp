// Whole-body centre of mass, its velocity and its Jacobian.
#pragma once

#include "dynamics/kinematics.hpp"

namespace vh {

// data.com (world) after forward kinematics at q.
const Vector3& centerOfMass(const Model& model, Data& data, const ConfigRef& q);
// data.com and data.vcom (world).
void centerOfMass(const Model& model, Data& data, const ConfigRef& q, const ConfigRef& v);

// data.Jcom (3 x nv, world axes) and data.com; also fills data.oJ and data.oYcrb.
void jacobianCenterOfMass(const Model& model, Data& data, const ConfigRef& q);

// Subtree inertias in the world frame, data.oYcrb, from data.oMi.
void computeSubtreeInertias(const Model& model, Data& data);

}  // namespace vh
