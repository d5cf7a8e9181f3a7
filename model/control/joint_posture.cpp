#include "control/joint_posture.hpp"

#include <Eigen/Cholesky>

#include "dynamics/crba.hpp"

namespace vh {

JointPostureGains postureGainsFromInertia(const Model& model, Data& data, const Eigen::VectorXd& q,
                                          double frequency, double damping_ratio) {
  const int n = model.nActuated();
  // The inertia a joint sees when the rest of the free-floating body can react: 1 / (M^-1)_ii,
  // at most M_ii. Sampled at 10 ms, a damping gain scaled by M_ii alone can exceed 2 m / T on
  // the joints whose reaction (the pelvis, the trunk) is light, and the loop goes unstable.
  const Eigen::MatrixXd inverse =
      crba(model, data, q).llt().solve(Eigen::MatrixXd::Identity(model.nv, model.nv));
  const Eigen::VectorXd inertia = inverse.diagonal().tail(n).cwiseInverse();
  return {inertia * frequency * frequency, inertia * 2.0 * damping_ratio * frequency};
}

void jointPostureTorque(const JointPostureGains& gains,
                        const Eigen::Ref<const Eigen::VectorXd>& theta_ref,
                        const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& v,
                        Eigen::Ref<Eigen::VectorXd> tau) {
  const int n = static_cast<int>(theta_ref.size());
  tau = gains.stiffness.cwiseProduct(theta_ref - q.tail(n)) - gains.damping.cwiseProduct(v.tail(n));
}

}  // namespace vh
