#include "dynamics/center_of_mass.hpp"

#include "dynamics/jacobians.hpp"

namespace vh {

const Vector3& centerOfMass(const Model& model, Data& data, const ConfigRef& q) {
  forwardKinematics(model, data, q);
  Vector3 first_moment = Vector3::Zero();
  for (int i = 0; i < model.nbodies; ++i)
    first_moment += model.inertia[i].mass * data.oMi[i].actPoint(model.inertia[i].com);
  data.com = first_moment / model.total_mass;
  return data.com;
}

void centerOfMass(const Model& model, Data& data, const ConfigRef& q, const ConfigRef& v) {
  forwardKinematics(model, data, q, v);
  Vector3 first_moment = Vector3::Zero(), momentum = Vector3::Zero();
  for (int i = 0; i < model.nbodies; ++i) {
    const Inertia& y = model.inertia[i];
    const Vector6& vi = data.v[i];
    first_moment += y.mass * data.oMi[i].actPoint(y.com);
    momentum += y.mass * (data.oMi[i].R * (vi.head<3>() + vi.tail<3>().cross(y.com)));
  }
  data.com = first_moment / model.total_mass;
  data.vcom = momentum / model.total_mass;
}

void computeSubtreeInertias(const Model& model, Data& data) {
  for (int i = 0; i < model.nbodies; ++i)
    data.oYcrb[i] = CompositeInertia::fromInertia(model.inertia[i].transformedBy(data.oMi[i]));
  for (int i = model.nbodies - 1; i > 0; --i) data.oYcrb[model.parent[i]] += data.oYcrb[i];
}

void jacobianCenterOfMass(const Model& model, Data& data, const ConfigRef& q) {
  computeJointJacobians(model, data, q);
  computeSubtreeInertias(model, data);
  // A joint moving with world motion [v_O; w] moves its subtree's CoM at v_O + w x c_sub, which
  // weighs m_sub / m in the whole-body CoM: column = (m_sub v_O + w x h_sub) / m.
  const double inv_mass = 1.0 / model.total_mass;
  for (int i = 0; i < model.nbodies; ++i) {
    const CompositeInertia& sub = data.oYcrb[i];
    const int first = model.idxV(i);
    for (int k = first; k < first + model.nvOf(i); ++k) {
      const auto col = data.oJ.col(k);
      data.Jcom.col(k) =
          inv_mass * (sub.mass * col.head<3>() + col.tail<3>().cross(sub.first_moment));
    }
  }
  data.com = data.oYcrb[0].first_moment * inv_mass;
}

}  // namespace vh
