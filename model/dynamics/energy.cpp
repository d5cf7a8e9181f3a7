#include "dynamics/energy.hpp"

namespace vh {

double kineticEnergy(const Model& model, Data& data, const ConfigRef& q, const ConfigRef& v) {
  forwardKinematics(model, data, q, v);
  double twice = 0.0;
  for (int i = 0; i < model.nbodies; ++i) twice += data.v[i].dot(model.inertia[i] * data.v[i]);
  data.kinetic_energy = 0.5 * twice;
  return data.kinetic_energy;
}

double potentialEnergy(const Model& model, Data& data, const ConfigRef& q) {
  forwardKinematics(model, data, q);
  double v = 0.0;
  for (int i = 0; i < model.nbodies; ++i) {
    const Inertia& y = model.inertia[i];
    v -= y.mass * model.gravity.dot(data.oMi[i].actPoint(y.com));
  }
  data.potential_energy = v;
  return data.potential_energy;
}

Vector6 spatialMomentum(const Model& model, Data& data, const ConfigRef& q, const ConfigRef& v) {
  forwardKinematics(model, data, q, v);
  Vector6 h = Vector6::Zero();
  for (int i = 0; i < model.nbodies; ++i) h += data.oMi[i].actForce(model.inertia[i] * data.v[i]);
  return h;
}

}  // namespace vh
