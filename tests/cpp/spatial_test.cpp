// The spatial algebra against its 6x6 matrix definitions.
#include <random>

#include <gtest/gtest.h>

#include "dynamics/configuration.hpp"
#include "multibody/spatial.hpp"

namespace vh {
namespace {

Matrix6 motionActionMatrix(const SE3& m) {  // [R, [p]R; 0, R]
  Matrix6 x = Matrix6::Zero();
  x.topLeftCorner<3, 3>() = m.R;
  x.topRightCorner<3, 3>() = skew(m.p) * m.R;
  x.bottomRightCorner<3, 3>() = m.R;
  return x;
}

struct Random {
  std::mt19937_64 rng{7};
  std::normal_distribution<double> n;
  Vector3 vec3() { return {n(rng), n(rng), n(rng)}; }
  Vector6 vec6() { return (Vector6() << vec3(), vec3()).finished(); }
  SE3 se3() { return exp6(vec6()); }
};

TEST(Spatial, ActionsMatchMatrices) {
  Random r;
  for (int k = 0; k < 20; ++k) {
    const SE3 m = r.se3();
    const Vector6 x = r.vec6();
    const Matrix6 X = motionActionMatrix(m);
    const Matrix6 Xstar = X.inverse().transpose();
    EXPECT_LT((m.actMotion(x) - X * x).norm(), 1e-12);
    EXPECT_LT((m.actInvMotion(x) - X.inverse() * x).norm(), 1e-12);
    EXPECT_LT((m.actForce(x) - Xstar * x).norm(), 1e-12);
    EXPECT_LT((m.actInvForce(x) - Xstar.inverse() * x).norm(), 1e-12);
    EXPECT_LT((m.actInvMotion(m.actMotion(x)) - x).norm(), 1e-12);
  }
}

TEST(Spatial, CrossProductsMatchMatrices) {
  Random r;
  const Vector6 m = r.vec6(), x = r.vec6();
  Matrix6 crm = Matrix6::Zero();  // [w]x [v]x; 0 [w]x
  crm.topLeftCorner<3, 3>() = skew(m.tail<3>());
  crm.topRightCorner<3, 3>() = skew(m.head<3>());
  crm.bottomRightCorner<3, 3>() = skew(m.tail<3>());
  EXPECT_LT((motionCross(m, x) - crm * x).norm(), 1e-12);
  EXPECT_LT((forceCross(m, x) + crm.transpose() * x).norm(), 1e-12);
}

TEST(Spatial, InertiaTransformsAndArticulatedTransform) {
  Random r;
  for (int k = 0; k < 20; ++k) {
    const Vector3 d = r.vec3().cwiseAbs() + Vector3::Constant(0.1);
    const Inertia y{2.5, r.vec3(),
                    Vector3(d.y() + d.z(), d.x() + d.z(), d.x() + d.y()).asDiagonal()};
    const SE3 aMb = r.se3();
    const Matrix6 X = motionActionMatrix(aMb);
    const Matrix6 expected = X.inverse().transpose() * y.matrix() * X.inverse();
    EXPECT_LT((y.transformedBy(aMb).matrix() - expected).norm(), 1e-11);
    EXPECT_LT((transformArticulatedInertia(aMb, y.matrix()) - expected).norm(), 1e-11);
    const Vector6 x = r.vec6();
    EXPECT_LT((y * x - y.matrix() * x).norm(), 1e-12);
    EXPECT_LT((CompositeInertia::fromInertia(y) * x - y.matrix() * x).norm(), 1e-12);
  }
}

TEST(Spatial, ExpAndLog) {
  Random r;
  for (int k = 0; k < 20; ++k) {
    Vector6 xi = r.vec6();
    xi.tail<3>() *= 0.5;  // angle below pi
    const SE3 m = exp6(xi);
    EXPECT_LT((m.R * m.R.transpose() - Matrix3::Identity()).norm(), 1e-12);
    EXPECT_LT((log3(m.R) - xi.tail<3>()).norm(), 1e-10);
    // small-angle branch agrees with the closed form
    Vector6 small = xi * 1e-5;
    const SE3 s = exp6(small);
    EXPECT_LT(
        (s.R - axisAngleRotation(small.tail<3>().normalized(), small.tail<3>().norm())).norm(),
        1e-15);
  }
}

}  // namespace
}  // namespace vh
