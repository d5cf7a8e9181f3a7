#include "dynamics/crba.hpp"

#include "dynamics/center_of_mass.hpp"
#include "dynamics/jacobians.hpp"

namespace vh {

// In the world frame (as Pinocchio does): with J_k the world motion of joint k and Y_i the
// world inertia of body i's subtree, M(j, k) = J_j . (Y_i J_k) for k in joint i and j in any
// joint that supports i; the other entries are zero.
const Eigen::MatrixXd& crba(const Model& model, Data& data, const ConfigRef& q) {
  computeJointJacobians(model, data, q);
  computeSubtreeInertias(model, data);
  data.M.setZero();
  for (int i = model.nbodies - 1; i >= 0; --i) {
    const CompositeInertia& yi = data.oYcrb[i];
    const int first = model.idxV(i);
    for (int k = first; k < first + model.nvOf(i); ++k) {
      const Vector6 momentum = yi * Vector6(data.oJ.col(k));
      for (int j = i; j >= 0; j = model.parent[j]) {
        const int jfirst = model.idxV(j);
        for (int l = jfirst; l < jfirst + model.nvOf(j); ++l) {
          const double m = data.oJ.col(l).dot(momentum);
          data.M(l, k) = m;
          data.M(k, l) = m;
        }
      }
    }
  }
  return data.M;
}

}  // namespace vh
