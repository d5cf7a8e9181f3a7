// Identities the dynamics algorithms must satisfy among themselves, at random states.
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "dynamics/aba.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/rnea.hpp"
#include "model_fixture.hpp"

namespace vh::test {
namespace {

constexpr int kStates = 20;

TEST(DynamicsIdentities, RneaEqualsMassMatrixTimesAccelerationPlusBias) {
  const Model& model = virtualHuman();
  Data data(model);
  std::mt19937_64 rng(1);
  for (int k = 0; k < kStates; ++k) {
    const State s = randomState(model, rng);
    const Eigen::VectorXd a = s.tau / 10.0;
    const Eigen::VectorXd tau = rnea(model, data, s.q, s.v, a);
    const Eigen::MatrixXd M = crba(model, data, s.q);
    const Eigen::VectorXd h = nonLinearEffects(model, data, s.q, s.v);
    EXPECT_LT(relativeError(tau, M * a + h), 1e-12);
    const Eigen::VectorXd g = computeGeneralizedGravity(model, data, s.q);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv);
    EXPECT_LT(relativeError(g, rnea(model, data, s.q, zero, zero)), 1e-14);
  }
}

TEST(DynamicsIdentities, AbaAgreesWithMassMatrixSolve) {
  const Model& model = virtualHuman();
  Data data(model);
  std::mt19937_64 rng(2);
  for (int k = 0; k < kStates; ++k) {
    const State s = randomState(model, rng);
    const Eigen::MatrixXd M = crba(model, data, s.q);
    const Eigen::VectorXd h = nonLinearEffects(model, data, s.q, s.v);
    const Eigen::VectorXd expected = M.llt().solve(s.tau - h);
    const Eigen::VectorXd ddq = aba(model, data, s.q, s.v, s.tau);
    EXPECT_LT(relativeError(ddq, expected), 1e-9);
  }
}

TEST(DynamicsIdentities, MassMatrixSymmetricPositiveDefinite) {
  const Model& model = virtualHuman();
  Data data(model);
  std::mt19937_64 rng(3);
  for (int k = 0; k < kStates; ++k) {
    const State s = randomState(model, rng);
    const Eigen::MatrixXd M = crba(model, data, s.q);
    EXPECT_EQ((M - M.transpose()).norm(), 0.0);
    const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues()[0];
    EXPECT_GT(smallest, 0.0);
    // 2E = v^T M v
    EXPECT_NEAR(2.0 * kineticEnergy(model, data, s.q, s.v), s.v.dot(M * s.v),
                1e-12 * s.v.dot(M * s.v));
    EXPECT_NEAR(M(0, 0), model.total_mass, 1e-12) << "root translation carries the whole mass";
  }
}

// Configuration along the free-motion curve q(t) = q (+) (t v + t^2/2 a), second-order exact.
Eigen::VectorXd along(const Model& model, const State& s, const Eigen::VectorXd& a, double t) {
  Eigen::VectorXd q(model.nq);
  integrateConfiguration(model, s.q, t * s.v + 0.5 * t * t * a, q);
  return q;
}

TEST(DynamicsIdentities, KineticEnergyRateIsPowerOfTorqueMinusGravity) {
  // dE/dt = v^T (tau - g) without contact (the Coriolis forces do no work).
  const Model& model = virtualHuman();
  Data data(model);
  std::mt19937_64 rng(4);
  for (int k = 0; k < kStates; ++k) {
    const State s = randomState(model, rng);
    const Eigen::VectorXd a = aba(model, data, s.q, s.v, s.tau);
    // light distal links give large accelerations: keep the step's change h |a| small
    const double h = 1e-6 / (1.0 + a.lpNorm<Eigen::Infinity>() / 100.0);
    const Eigen::VectorXd q_plus = along(model, s, a, h), q_minus = along(model, s, a, -h);
    const Eigen::VectorXd v_plus = s.v + h * a, v_minus = s.v - h * a;
    const double rate = (kineticEnergy(model, data, q_plus, v_plus) -
                         kineticEnergy(model, data, q_minus, v_minus)) /
                        (2.0 * h);
    const Eigen::VectorXd g = computeGeneralizedGravity(model, data, s.q);
    const double power = s.v.dot(s.tau - g);
    EXPECT_NEAR(rate, power, 1e-6 * (std::abs(power) + s.v.norm() * s.tau.norm()));
  }
}

TEST(DynamicsIdentities, PotentialEnergyGradientIsGravity) {
  // g(q) = dV/dq along the velocity basis (root directions in the root frame).
  const Model& model = virtualHuman();
  Data data(model);
  std::mt19937_64 rng(5);
  const double h = 1e-6;
  const State s = randomState(model, rng);
  const Eigen::VectorXd g = computeGeneralizedGravity(model, data, s.q);
  Eigen::VectorXd q(model.nq);
  for (int k = 0; k < model.nv; ++k) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(model.nv, k);
    integrateConfiguration(model, s.q, h * e, q);
    const double up = potentialEnergy(model, data, q);
    integrateConfiguration(model, s.q, -h * e, q);
    const double down = potentialEnergy(model, data, q);
    EXPECT_NEAR((up - down) / (2.0 * h), g[k], 1e-6 * (1.0 + std::abs(g[k]))) << "dof " << k;
  }
}

TEST(DynamicsIdentities, MassMatrixRateMinusTwoCoriolisIsSkew) {
  // Joint block with the root at rest (angles are holonomic coordinates there): Christoffel
  // C(q, v)_ij = sum_k 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) v_k from finite differences
  // of crba. Checks that Mdot - 2C is skew, and that C v is RNEA's velocity term.
  const Model& model = virtualHuman();
  Data data(model);
  std::mt19937_64 rng(6);
  const State s = randomState(model, rng);
  const int n = model.nActuated();
  Eigen::VectorXd v = s.v;
  v.head<6>().setZero();
  std::vector<Eigen::MatrixXd> dM(n);
  const double h = 1e-6;
  Eigen::VectorXd q = s.q;
  for (int k = 0; k < n; ++k) {
    q[Model::kRootNq + k] = s.q[Model::kRootNq + k] + h;
    const Eigen::MatrixXd up = crba(model, data, q).bottomRightCorner(n, n);
    q[Model::kRootNq + k] = s.q[Model::kRootNq + k] - h;
    const Eigen::MatrixXd down = crba(model, data, q).bottomRightCorner(n, n);
    q[Model::kRootNq + k] = s.q[Model::kRootNq + k];
    dM[k] = (up - down) / (2.0 * h);
  }
  const Eigen::VectorXd qd = v.tail(n);
  Eigen::MatrixXd Mdot = Eigen::MatrixXd::Zero(n, n), C = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n; ++k) Mdot += dM[k] * qd[k];
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        C(i, j) += 0.5 * (dM[k](i, j) + dM[j](i, k) - dM[i](j, k)) * qd[k];
  const Eigen::MatrixXd N = Mdot - 2.0 * C;
  EXPECT_LT((N + N.transpose()).norm(), 1e-6 * Mdot.norm());
  // RNEA with the root held still (its acceleration zero) gives the joint rows of C v + g.
  const Eigen::VectorXd h_joint = nonLinearEffects(model, data, s.q, v).tail(n) -
                                  computeGeneralizedGravity(model, data, s.q).tail(n);
  EXPECT_LT(relativeError(Eigen::VectorXd(C * qd), h_joint), 1e-6);
}

}  // namespace
}  // namespace vh::test
