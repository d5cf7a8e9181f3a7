#include "dynamics/kinematics.hpp"

#include <Eigen/Geometry>

namespace vh {

SE3 jointTransform(const Model& model, int body, const ConfigRef& q) {
  if (body == 0) {
    const Eigen::Map<const Eigen::Quaterniond> quat(q.data() + 3);
    return {quat.toRotationMatrix(), q.head<3>()};
  }
  const SE3& placement = model.joint_placement[body];
  const Matrix3 rotation = axisAngleRotation(model.axis[body], q[model.idxQ(body)]);
  return {placement.R * rotation, placement.p};
}

void forwardKinematics(const Model& model, Data& data, const ConfigRef& q) {
  for (int i = 0; i < model.nbodies; ++i) {
    data.liMi[i] = jointTransform(model, i, q);
    const int parent = model.parent[i];
    data.oMi[i] = parent < 0 ? data.liMi[i] : data.oMi[parent] * data.liMi[i];
  }
}

void forwardKinematics(const Model& model, Data& data, const ConfigRef& q, const ConfigRef& v) {
  forwardKinematics(model, data, q);
  data.v[0] = v.head<6>();
  for (int i = 1; i < model.nbodies; ++i) {
    data.v[i] = data.liMi[i].actInvMotion(data.v[model.parent[i]]);
    data.v[i].tail<3>() += model.axis[i] * v[model.idxV(i)];
  }
}

void updateFramePlacements(const Model& model, Data& data) {
  for (std::size_t k = 0; k < model.frames.size(); ++k) {
    const Frame& frame = model.frames[k];
    data.oMf[k] = data.oMi[frame.body] * frame.placement;
  }
}

Vector6 frameVelocity(const Model& model, const Data& data, int frame) {
  const Frame& f = model.frames[frame];
  const Vector6& vb = data.v[f.body];
  const Matrix3& R = data.oMi[f.body].R;
  Vector6 out;
  out.head<3>() = R * (vb.head<3>() + vb.tail<3>().cross(f.placement.p));
  out.tail<3>() = R * vb.tail<3>();
  return out;
}

}  // namespace vh
