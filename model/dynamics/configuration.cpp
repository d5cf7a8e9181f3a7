#include "dynamics/configuration.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace vh {

SE3 exp6(const Vector6& twist) {
  const Vector3 v = twist.head<3>(), w = twist.tail<3>();
  const double theta = w.norm();
  const Matrix3 W = skew(w);
  double a, b, c;      // sin t / t, (1 - cos t) / t^2, (t - sin t) / t^3
  if (theta < 1e-4) {  // Taylor series, exact to double precision at this size
    const double t2 = theta * theta;
    a = 1.0 - t2 / 6.0;
    b = 0.5 - t2 / 24.0;
    c = 1.0 / 6.0 - t2 / 120.0;
  } else {
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / (theta * theta);
    c = (theta - std::sin(theta)) / (theta * theta * theta);
  }
  const Matrix3 W2 = W * W;
  return {Matrix3::Identity() + a * W + b * W2, (Matrix3::Identity() + b * W + c * W2) * v};
}

Vector3 log3(const Matrix3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

void integrateConfiguration(const Model& model, const ConfigRef& q, const ConfigRef& dv,
                            Eigen::Ref<Eigen::VectorXd> q_out) {
  const Eigen::Map<const Eigen::Quaterniond> quat(q.data() + 3);
  const SE3 root(quat.toRotationMatrix(), q.head<3>());
  const SE3 moved = root * exp6(dv.head<6>());
  Eigen::Quaterniond quat_out(moved.R);
  // keep the hemisphere of the input quaternion, so that small steps give small changes
  if (quat_out.coeffs().dot(quat.coeffs()) < 0.0) quat_out.coeffs() *= -1.0;
  const int n = model.nActuated();
  q_out.tail(n) = q.tail(n) + dv.tail(n);
  q_out.head<3>() = moved.p;
  q_out.segment<4>(3) = quat_out.normalized().coeffs();
}

Eigen::VectorXd randomConfiguration(const Model& model, std::mt19937_64& rng) {
  Eigen::VectorXd q(model.nq);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> normal;
  for (int k = 0; k < 3; ++k) q[k] = unit(rng);
  Eigen::Vector4d quat;
  for (int k = 0; k < 4; ++k) quat[k] = normal(rng);
  q.segment<4>(3) = quat.normalized();
  for (int j = 0; j < model.nActuated(); ++j) {
    std::uniform_real_distribution<double> range(model.lower_limit[j], model.upper_limit[j]);
    q[Model::kRootNq + j] = range(rng);
  }
  return q;
}

}  // namespace vh
