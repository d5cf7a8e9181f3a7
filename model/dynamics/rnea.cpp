#include "dynamics/rnea.hpp"

namespace vh {
namespace {

// Gravity enters as an upward acceleration of the base (Featherstone's trick).
Vector6 baseAcceleration(const Model& model) {
  Vector6 a = Vector6::Zero();
  a.head<3>() = -model.gravity;
  return a;
}

// One pass of RNEA into `out`; with_velocity = false skips the velocity-product terms.
template <bool with_velocity, bool with_acceleration>
void rneaPass(const Model& model, Data& data, const ConfigRef& q, const ConfigRef& v,
              const ConfigRef& a, Eigen::VectorXd& out) {
  forwardKinematics(model, data, q);
  for (int i = 0; i < model.nbodies; ++i) {
    const SE3& liMi = data.liMi[i];
    const Inertia& y = model.inertia[i];
    Vector6& vi = data.v[i];
    Vector6& ai = data.a[i];
    if (i == 0) {
      vi = with_velocity ? Vector6(v.head<6>()) : Vector6::Zero();
      ai = liMi.actInvMotion(baseAcceleration(model));
      if (with_acceleration) ai += a.head<6>();
    } else {
      const int parent = model.parent[i];
      const int iv = model.idxV(i);
      ai = liMi.actInvMotion(data.a[parent]);
      if (with_acceleration) ai.tail<3>() += model.axis[i] * a[iv];
      if (with_velocity) {
        vi = liMi.actInvMotion(data.v[parent]);
        Vector6 joint_velocity = Vector6::Zero();
        joint_velocity.tail<3>() = model.axis[i] * v[iv];
        vi += joint_velocity;
        ai += motionCross(vi, joint_velocity);
      }
    }
    data.f[i] = y * ai;
    if (with_velocity) data.f[i] += forceCross(vi, y * vi);
  }
  for (int i = model.nbodies - 1; i > 0; --i) {
    out[model.idxV(i)] = model.axis[i].dot(data.f[i].tail<3>());
    data.f[model.parent[i]] += data.liMi[i].actForce(data.f[i]);
  }
  out.head<6>() = data.f[0];
}

}  // namespace

const Eigen::VectorXd& rnea(const Model& model, Data& data, const ConfigRef& q, const ConfigRef& v,
                            const ConfigRef& a) {
  rneaPass<true, true>(model, data, q, v, a, data.tau);
  return data.tau;
}

const Eigen::VectorXd& nonLinearEffects(const Model& model, Data& data, const ConfigRef& q,
                                        const ConfigRef& v) {
  rneaPass<true, false>(model, data, q, v, v, data.nle);
  return data.nle;
}

const Eigen::VectorXd& computeGeneralizedGravity(const Model& model, Data& data,
                                                 const ConfigRef& q) {
  rneaPass<false, false>(model, data, q, q, q, data.g);
  return data.g;
}

}  // namespace vh
