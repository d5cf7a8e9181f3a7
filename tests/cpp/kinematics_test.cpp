// Frame and CoM Jacobians against finite differences of the placements.
#include "dynamics/center_of_mass.hpp"
#include "dynamics/jacobians.hpp"
#include "model_fixture.hpp"

namespace vh::test {
namespace {

const char* kFrames[] = {"lhand", "rhand", "lfoot_c1", "lfoot_c4", "rfoot_c2", "rfoot_c3", "head"};

TEST(Kinematics, FrameJacobianTimesVelocityIsFiniteDifferenceVelocity) {
  const Model& model = virtualHuman();
  Data data(model);
  std::mt19937_64 rng(11);
  Matrix6x J(6, model.nv);
  Eigen::VectorXd q_plus(model.nq), q_minus(model.nq);
  const double h = 1e-6;
  for (int k = 0; k < 10; ++k) {
    const State s = randomState(model, rng);
    integrateConfiguration(model, s.q, h * s.v, q_plus);
    integrateConfiguration(model, s.q, -h * s.v, q_minus);
    for (const char* name : kFrames) {
      const int f = model.frameId(name);
      forwardKinematics(model, data, q_plus);
      updateFramePlacements(model, data);
      const SE3 plus = data.oMf[f];
      forwardKinematics(model, data, q_minus);
      updateFramePlacements(model, data);
      const SE3 minus = data.oMf[f];
      Vector6 fd;
      fd.head<3>() = (plus.p - minus.p) / (2.0 * h);
      fd.tail<3>() = log3(plus.R * minus.R.transpose()) / (2.0 * h);

      computeJointJacobians(model, data, s.q);
      frameJacobian(model, data, f, J);
      const Vector6 Jv = J * s.v;
      EXPECT_LT(relativeError(Jv, fd), 1e-7) << name;
      forwardKinematics(model, data, s.q, s.v);
      EXPECT_LT(relativeError(frameVelocity(model, data, f), Jv), 1e-12) << name;
    }
  }
}

TEST(Kinematics, CenterOfMassJacobianAndVelocity) {
  const Model& model = virtualHuman();
  Data data(model);
  std::mt19937_64 rng(12);
  Eigen::VectorXd q_plus(model.nq), q_minus(model.nq);
  const double h = 1e-6;
  for (int k = 0; k < 10; ++k) {
    const State s = randomState(model, rng);
    integrateConfiguration(model, s.q, h * s.v, q_plus);
    integrateConfiguration(model, s.q, -h * s.v, q_minus);
    const Vector3 plus = centerOfMass(model, data, q_plus);
    const Vector3 minus = centerOfMass(model, data, q_minus);
    const Vector3 fd = (plus - minus) / (2.0 * h);
    jacobianCenterOfMass(model, data, s.q);
    const Vector3 com = data.com;
    const Vector3 Jv = data.Jcom * s.v;
    EXPECT_LT(relativeError(Jv, fd), 1e-7);
    centerOfMass(model, data, s.q, s.v);
    EXPECT_LT(relativeError(data.vcom, Jv), 1e-12);
    EXPECT_LT(relativeError(data.com, com), 1e-14);
  }
}

}  // namespace
}  // namespace vh::test
