// Kinetic and gravitational potential energy, and momentum.
#pragma once

#include "dynamics/kinematics.hpp"

namespace vh {

// E = 1/2 sum v_i^T I_i v_i (data.kinetic_energy).
double kineticEnergy(const Model& model, Data& data, const ConfigRef& q, const ConfigRef& v);
// V = -sum m_i g . c_i (data.potential_energy); zero at CoM height 0.
double potentialEnergy(const Model& model, Data& data, const ConfigRef& q);
// Spatial momentum [linear; angular about the world origin] in the world frame.
Vector6 spatialMomentum(const Model& model, Data& data, const ConfigRef& q, const ConfigRef& v);

}  // namespace vh
